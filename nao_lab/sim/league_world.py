"""The league's 2026 physics in process: rcsssmj's own simulation, stepped without its server.

``rcssservermj`` is a thread per connection around ``SoccerSimulation``; this module drives the
same ``SoccerSimulation`` (the same world, field, rules, referee and robot MJCF, MuJoCo 3.5.0, 4
substeps, the PD law of its actuators, its perceptions) in one thread, with the server's own
parsers for agent actions and monitor commands and its own perception encoder, in the order of
the server's default (parallel) update loop. So a command stream gives here what it gives on the
server, without sockets, threads or sync waits (``tests/sim/test_league_conformance.py``).

It imports ``rcsssmj``, so it runs in the league's interpreter (``.venv/league``): nao-lab's own
interpreter has MuJoCo 4.0.0. ``python .../league_world.py`` (run as a file, importing nothing of nao-lab) is that child's program: frames
on stdin (4-byte big-endian length, then a tag byte: ``A`` an agent message, ``M`` a monitor
command), perceptions out on stdout framed as the server frames them. ``LeagueWorld`` in
``nao_lab.sim.league_link`` starts and speaks to it. Only numpy, mujoco and rcsssmj are imported.
"""

from __future__ import annotations

import logging
import os
import struct
import sys
from dataclasses import dataclass

AGENT, MONITOR = b"A", b"M"  # the tag byte of a frame to the child


@dataclass(frozen=True)
class _Joining:
    """What ``add_players`` reads of a joining agent (the server passes its RemoteSoccerAgent)."""

    model_name: str
    team_name: str
    player_no: int


class InProcessLeague:
    """One league world with one agent, stepped as ``rcssservermj --sync`` steps it."""

    def __init__(self) -> None:
        # the server's defaults (rcsssmj.__main__): the default rule book, its field, phase 0
        from rcsssmj.games.soccer.game_phase import GamePhase
        from rcsssmj.games.soccer.server.soccer_action_parser import SoccerActionParser
        from rcsssmj.games.soccer.server.soccer_command_parser import SoccerCommandParser
        from rcsssmj.games.soccer.sim.soccer_referee import SoccerReferee
        from rcsssmj.games.soccer.sim.soccer_sim import SoccerSimulation
        from rcsssmj.games.soccer.soccer_fields import create_soccer_field
        from rcsssmj.games.soccer.soccer_rules import SoccerRuleBooks, create_soccer_rule_book
        from rcsssmj.server.perception_encoder import DefaultPerceptionEncoder

        rules = create_soccer_rule_book(SoccerRuleBooks.SSIM.value)
        self.sim = SoccerSimulation(field=create_soccer_field(rules.default_field_version.value), rules=rules,
                                    referee=SoccerReferee(), initial_game_phase=GamePhase.from_value(0))
        if not self.sim.init():
            raise RuntimeError("rcsssmj could not build its world")
        self.actions, self.commands = SoccerActionParser(), SoccerCommandParser()
        self.encoder = DefaultPerceptionEncoder()
        self.joining: _Joining | None = None
        self.agent = None
        # the server steps its world before anyone joins (and a robot joining an unstepped world
        # crashes rcsssmj 0.2.1's audio engine): one step here
        self.sim.step([])

    def join(self, init: bytes) -> None:
        request = self.actions.parse_init(init)
        if request is None:
            raise ValueError(f"not an init message: {init[:60]!r}")
        self.joining = _Joining(request.model_name, request.team_name, request.player_no)

    def cycle(self, action: bytes | None, monitor: list[bytes]) -> bytes:
        """One cycle of the server's loop: the agent's reply to the last perception (None on the
        cycle it joins, as the server collects none then) and the monitor's commands in, this
        cycle's perception out."""
        active = self.agent is not None
        if not active and self.joining is not None:
            self.agent = self.sim.add_players([self.joining])[0]
            if self.agent is None:
                raise ValueError(f"the league refused the agent {self.joining}")
        self.sim.generate_perceptions()
        if active:
            self.agent.set_actions(self.actions.parse_action(action or b"", self.agent.agent_id.prefix))
        out = self.encoder.encode(self.agent.perceptions) if self.agent is not None else b""
        commands = []
        for text in monitor:
            commands.extend(self.commands.parse(text))
        self.sim.step(commands)
        return out or b"(syn)"


def _read(stream, n: int) -> bytes:
    data = stream.read(n)
    if len(data) < n:
        raise EOFError
    return data


def serve(inp=None, out=None) -> None:
    """The child's loop: the first agent frame is the init; each later one ends a cycle."""
    logging.disable(logging.CRITICAL)  # rcsssmj logs each join and command: the parent reads only frames
    inp = inp or sys.stdin.buffer
    if out is None:
        # MuJoCo prints its warnings on fd 1 from C: frames go out on a copy of it, and fd 1 to stderr
        out = os.fdopen(os.dup(1), "wb")
        os.dup2(2, 1)
    world = InProcessLeague()
    monitor: list[bytes] = []
    first = True
    try:
        while True:
            size, = struct.unpack(">I", _read(inp, 4))
            body = _read(inp, size)
            tag, msg = body[:1], body[1:]
            if tag == MONITOR:
                monitor.append(msg)
                continue
            if first:
                world.join(msg)
                reply = world.cycle(None, monitor)
                first = False
            else:
                reply = world.cycle(msg, monitor)
            monitor = []
            out.write(struct.pack(">I", len(reply)) + reply)
            out.flush()
    except EOFError:
        return


def bench(cycles: int, commands: bytes, place: list[bytes]) -> dict:
    """Cycles per second of this world under one command per cycle (``commands``, after the
    monitor's ``place``), against MuJoCo's bare ``mj_step`` of 4 substeps on the same compiled
    model and data (the limit: no perceptions, no referee, no parsing)."""
    import time

    import mujoco

    logging.disable(logging.CRITICAL)
    world = InProcessLeague()
    world.join(b"(init T1 naolab 1)")
    world.cycle(None, [])
    world.cycle(commands, place)
    start = time.perf_counter()
    for _ in range(cycles):
        world.cycle(commands, [])
    loop = cycles / (time.perf_counter() - start)
    model, data = world.sim.mj_model, world.sim.mj_data
    start = time.perf_counter()
    for _ in range(cycles):
        mujoco.mj_step(model, data, world.sim.n_substeps)
    bare = cycles / (time.perf_counter() - start)
    return {"loop_cycles_per_s": loop, "bare_mj_step_cycles_per_s": bare, "mujoco": mujoco.__version__}


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--bench":  # --bench CYCLES COMMANDS PLACE...
        import json

        print(json.dumps(bench(int(sys.argv[2]), sys.argv[3].encode(), [a.encode() for a in sys.argv[4:]])))
    else:
        serve()
