"""One robot in a league 2026 world, wherever the world runs: the seam the league's engines share.

A ``LeagueLink`` carries the league's own messages, so what runs over it does not know where the
physics is: ``perceive()`` is a cycle's perception as the server frames it, ``act(commands)``
the reply (effector expressions; ``(syn)`` is added), ``monitor(command)`` a trainer command
(``(agent ...)``, ``(ball ...)``, ``(playMode ...)``) applied at the end of the cycle the next
``act`` closes. Two kinds:

- ``InProcessLink``: rcsssmj's simulation in a child of the league's interpreter
  (``nao_lab.sim.league_world``), one thread, no sockets; stdin/stdout pipes.
- ``ServerLink``: a real ``rcssservermj`` (``nao_lab.sim.league_server``), its agent and monitor ports.

Both die with their starter and leave no process behind (``close()``, or the parent-death signal).
"""

from __future__ import annotations

import struct
import subprocess
import tempfile
import time
from pathlib import Path

from nao_lab.errors import NaoLabError
from nao_lab.parent_death import kill_me_with_my_parent
from nao_lab.paths import LEAGUE_ENV
from nao_lab.sim.league_server import LeagueServer, server_command

AGENT, MONITOR = b"A", b"M"  # nao_lab.sim.league_world's tags (that module imports rcsssmj: not here)
WORLD_PROGRAM = Path(__file__).with_name("league_world.py")


class LeagueDied(NaoLabError):
    """The league's world (server or child) stopped answering: the trial is retried elsewhere."""


def league_python() -> Path:
    server_command()  # one message for an absent league interpreter
    return LEAGUE_ENV / "bin" / "python"


class InProcessLink:
    """The league's physics stepped by rcsssmj's own code in a child of ``.venv/league``."""

    def __init__(self, model: str = "T1", team: str = "naolab", unum: int = 1) -> None:
        if not team.isalnum():
            raise ValueError(f"team={team!r}: letters and digits only")
        # run as a file: it imports nothing of nao-lab (whose package needs nao-lab's interpreter)
        self.errors = tempfile.TemporaryFile()  # its warnings, read for the message if it dies (a pipe could fill)
        self.proc = subprocess.Popen([str(league_python()), str(WORLD_PROGRAM)],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.errors,
                                     start_new_session=True, preexec_fn=kill_me_with_my_parent)
        self._send(AGENT, f"(init {model} {team} {unum})".encode())

    def _send(self, tag: bytes, msg: bytes) -> None:
        try:
            self.proc.stdin.write(struct.pack(">I", len(msg) + 1) + tag + msg)
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError) as err:
            raise self._died(err) from None

    def _died(self, why) -> LeagueDied:
        self.proc.kill()
        self.proc.wait()
        self.errors.seek(0)
        tail = self.errors.read().decode(errors="replace").strip().splitlines()[-1:]
        return LeagueDied(f"the league's in-process world stopped ({why}{'; ' + tail[0] if tail else ''})")

    def perceive(self) -> bytes:
        head = self.proc.stdout.read(4)
        if len(head) < 4:
            raise self._died(f"exit code {self.proc.poll()}")
        size, = struct.unpack(">I", head)
        return self.proc.stdout.read(size)

    def act(self, commands: bytes = b"") -> None:
        self._send(AGENT, commands + b"(syn)")

    def monitor(self, command: bytes) -> None:
        self._send(MONITOR, command)

    @property
    def pids(self) -> list[int]:
        return [self.proc.pid]

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.stdin.close()  # its loop ends at end of input
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.proc.stdout.close()
        self.errors.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class ServerLink:
    """One robot on a real ``rcssservermj`` of its own."""

    # A monitor command and the agent's reply travel on two sockets, and the server's loop takes
    # them apart: each cycle it waits for the reply, sends the perception, then takes the
    # monitor's queue and steps. A command sent while that cycle's tail still runs would land a
    # cycle early, so it goes out once the server waits for the reply (it does, this long after
    # a perception: its tail takes a few ms), and the reply follows this long behind it (the
    # monitor's thread queues it meanwhile). Its monitor messages cannot say when: it writes one
    # every second step. Paid once per placement, not per cycle.
    MONITOR_LEAD = 0.1  # s

    def __init__(self, model: str = "T1", team: str = "naolab", unum: int = 1) -> None:
        self.server = LeagueServer()
        try:
            self.agent = self.server.agent(model, team, unum)
        except BaseException:
            self.server.close()
            raise
        self._placed = False

    def perceive(self) -> bytes:
        try:
            return self.agent.read()
        except (OSError, ConnectionError, ValueError) as err:
            raise LeagueDied(f"the league's server stopped answering ({err}; "
                             f"{'running' if self.server.alive() else 'exited'})") from None

    def act(self, commands: bytes = b"") -> None:
        if self._placed:
            time.sleep(self.MONITOR_LEAD)
            self._placed = False
        try:
            self.agent.act(commands)
        except OSError as err:
            raise LeagueDied(f"the league's server stopped answering ({err})") from None

    def monitor(self, command: bytes) -> None:
        if not self._placed:
            time.sleep(self.MONITOR_LEAD)
        self.server.command(command)
        self._placed = True

    @property
    def pids(self) -> list[int]:
        return [self.server.pid]

    def close(self) -> None:
        self.agent.close()
        self.server.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

