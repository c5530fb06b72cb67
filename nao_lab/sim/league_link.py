"""One robot in a league 2026 world, wherever the world runs: the seam the league's engines share.

Each kind has ``perceive()`` (this cycle's perception), ``act(command)`` (the reply that closes
the cycle) and ``monitor(command)`` (a trainer command, ``(agent ...)``, ``(ball ...)``,
``(playMode ...)``, applied at the end of the cycle the next ``act`` closes). Three kinds:

- ``ServerLink``: a real ``rcssservermj`` (``nao_lab.sim.league_server``), its agent and monitor
  ports; the server's own text (S-expressions) both ways.
- ``InProcessLink``: rcsssmj's simulation in a child of the league's interpreter
  (``nao_lab.sim.league_world.InProcessLeague``), one thread, no sockets, the same text.
- ``LeanLink``: the same world stepped as the server steps it, without its text, vision, audio or
  referee (``LeanLeague``): numbers both ways, ``Layout`` says where each sits and turns the
  server's text into the same numbers (``tests/sim/test_league_conformance.py``: all three agree).

Each dies with its starter and leaves no process behind (``close()``, or the parent-death signal).
"""

from __future__ import annotations

import json
import struct
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from nao_lab.errors import WorldDied
from nao_lab.parent_death import kill_me_with_my_parent
from nao_lab.paths import LEAGUE_ENV
from nao_lab.sim.league_server import LeagueServer, server_command
from nao_lab.sim.sexp import parse

AGENT, MONITOR, LEAN, LEAN_POSES, COMMAND, RESET, BATCH = b"A", b"M", b"L", b"P", b"C", b"R", b"B"  # league_world's tags (it imports rcsssmj)
# league_world.TRUTH: the lean world's truths, then the ball as the agent's vision sees it (distance m,
# azimuth deg, elevation deg from the camera: the server's text's ``(See ... (B (pol d az el)))``)
TRUTH = (("ball_vel", 3), ("feet_pos", 6), ("feet_quat", 8), ("ball_touch", 3), ("ball_seen", 3))
WORLD_PROGRAM = Path(__file__).with_name("league_world.py")


class LeagueDied(WorldDied):
    """The league's world (server or child) stopped answering: the trial is retried elsewhere."""


def league_python() -> Path:
    server_command()  # one message for an absent league interpreter
    return LEAGUE_ENV / "bin" / "python"


class _Child:
    """A child of the league's interpreter running ``league_world.py``, spoken to in frames."""

    def __init__(self, first: tuple[bytes, bytes]) -> None:
        # run as a file: it imports nothing of nao-lab (whose package needs nao-lab's interpreter)
        self.errors = tempfile.TemporaryFile()  # its warnings, read for the message if it dies (a pipe could fill)
        self.proc = subprocess.Popen([str(league_python()), str(WORLD_PROGRAM)],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.errors,
                                     start_new_session=True, preexec_fn=kill_me_with_my_parent)
        self._send(*first)

    def _send(self, tag: bytes, msg: bytes) -> None:
        try:
            self.proc.stdin.write(struct.pack(">I", len(msg) + 1) + tag + msg)
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError) as err:
            raise self._died(err) from None

    def _read(self) -> bytes:
        head = self.proc.stdout.read(4)
        if len(head) < 4:
            raise self._died(f"exit code {self.proc.poll()}")
        size, = struct.unpack(">I", head)
        body = self.proc.stdout.read(size)
        if len(body) < size:  # it died while it wrote
            raise self._died(f"a frame cut short, exit code {self.proc.poll()}")
        return body

    def _died(self, why) -> LeagueDied:
        self.proc.kill()
        self.proc.wait()
        self.errors.seek(0)
        tail = self.errors.read().decode(errors="replace").strip().splitlines()[-1:]
        return LeagueDied(f"the league's in-process world stopped ({why}{'; ' + tail[0] if tail else ''})")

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


def _init(model: str, team: str, unum: int) -> bytes:
    if not team.isalnum():  # the server drops a team name that is not one plain word
        raise ValueError(f"team={team!r}: letters and digits only")
    return f"(init {model} {team} {unum})".encode()


class InProcessLink(_Child):
    """The league's physics stepped by rcsssmj's own code in a child of ``.venv/league``, spoken
    to in the server's own messages."""

    def __init__(self, model: str = "T1", team: str = "naolab", unum: int = 1) -> None:
        super().__init__((AGENT, _init(model, team, unum)))

    def reset(self) -> bool:
        """Nothing (False): rcsssmj's world runs on, as the server's does (``ServerLink.reset``)."""
        return False

    def perceive(self) -> bytes:
        return self._read()

    def act(self, commands: bytes = b"") -> None:
        self._send(AGENT, commands + b"(syn)")


class LeanLink(_Child):
    """The league's physics without the server's messages (``league_world.LeanLeague``): a
    command is a (5, joints) array (target angle deg, target speed deg/s, kp, kd, torque N m per
    joint, ``layout.joints`` order), a perception a ``layout``-ordered float64 vector, the values
    the server would print."""

    def __init__(self, model: str = "T1", team: str = "naolab", unum: int = 1, poses: bool = False) -> None:
        """``poses``: each perception ends with every body's world position and quaternion (w x y z)."""
        super().__init__((LEAN_POSES if poses else LEAN, _init(model, team, unum)))
        self.layout = Layout.from_json(json.loads(self._read()))

    def perceive(self) -> np.ndarray:
        return np.frombuffer(self._read(), dtype=np.float64)

    def reset(self) -> bool:
        """The world as it was when the robot joined (``LeanLeague.reset``): its first perception
        is the next ``perceive``."""
        self._send(RESET, b"")
        return True

    def act(self, command: np.ndarray) -> None:
        self._send(COMMAND, np.ascontiguousarray(command, dtype=np.float64).tobytes())

    def act_many(self, commands: np.ndarray) -> np.ndarray:
        """k cycles at once, (k, 5, joints) commands: their k perceptions, (k, layout.size), as k
        ``act`` and ``perceive`` pairs would give them, in one exchange (the pipe's round trip,
        not the physics, was about half of each cycle's time)."""
        self._send(BATCH, np.ascontiguousarray(commands, dtype=np.float64).tobytes())
        return np.frombuffer(self._read(), dtype=np.float64).reshape(len(commands), self.layout.size)


class Layout:
    """Where each reading sits in a perception vector, and the joints' order in a command."""

    def __init__(self, joints: list[str], effectors: list[str], fields: list[tuple[str, int]],
                 bodies: list[str] = (), ball_radius: float | None = None) -> None:
        self.joints, self.effectors, self.bodies = tuple(joints), tuple(effectors), tuple(bodies)
        self.ball_radius = ball_radius  # m, the world's ball (a started lean world's; None: not read)
        self._joint = {name.encode(): k for k, name in enumerate(self.joints)}  # a perception's HJ name -> index
        self.slices: dict[str, slice] = {}
        at = 0
        for name, size in fields:
            self.slices[name] = slice(at, at + size)
            at += size
        self.size = at

    @classmethod
    def from_json(cls, d: dict) -> "Layout":
        return cls(d["joints"], d["effectors"], [tuple(f) for f in d["fields"]], d.get("bodies", []), d.get("ball_radius"))

    @classmethod
    def of(cls, spec) -> "Layout":
        """The layout a lean world of ``spec`` (a ``LeagueRobotSpec``) reports, without starting
        one: its joints in the MJCF's order (its sensors' too: the conformance test checks it)."""
        n = len(spec.joints)
        return cls([f"q_{j.perceptor}" for j in spec.joints], [j.effector for j in spec.joints],
                   [("time", 1), ("q", n), ("qd", n), ("gyro", 3), ("acc", 3), ("quat", 4), ("pos", 3), ("ball", 3),
                    ("self", 3), *TRUTH])

    def __eq__(self, other) -> bool:
        return isinstance(other, Layout) and (self.joints, self.effectors, self.slices) == (
            other.joints, other.effectors, other.slices)

    def commands(self, command: np.ndarray) -> bytes:
        """The same command as the server's text: every number as Python writes a float, which
        reads back as the same float (so server and lean world get one command to the bit)."""
        return "".join(f"({e} {q!r} {dq!r} {kp!r} {kd!r} {tau!r})" for e, q, dq, kp, kd, tau
                       in zip(self.effectors, *command.tolist())).encode()

    def perception(self, message: bytes) -> np.ndarray:
        """A perception in the server's text as the lean world's vector (the readings the two share)."""
        out = np.full(self.size, np.nan)
        q, qd = self.slices["q"], self.slices["qd"]
        for e in parse(message):
            if not isinstance(e, list) or not e:
                continue
            tag = e[0]
            if tag == b"time":
                out[self.slices["time"]] = float(e[1][1])
            elif tag == b"HJ":
                fields = {f[0]: f[1] for f in e[1:]}
                k = self._joint[fields[b"n"]]
                out[q.start + k], out[qd.start + k] = float(fields[b"ax"]), float(fields[b"vx"])
            elif tag == b"See":  # every second cycle; the ball only while it is in view
                for seen in e[1:]:
                    if isinstance(seen, list) and seen and seen[0] == b"B":
                        out[self.slices["ball_seen"]] = [float(x) for x in seen[1][1:4]]
            elif tag in (b"GYR", b"ACC", b"quat", b"pos"):
                out[self.slices[{b"GYR": "gyro", b"ACC": "acc"}.get(tag, tag.decode())]] = [float(x) for x in e[2][1:]]
        return out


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

    def reset(self) -> bool:
        """Nothing (False): the server's world runs on between trials, as in a game (each trial's placement
        puts the robot down afresh). A new server would not make trials repeat either: its world
        steps freely until an agent joins, a number of steps that depends on timing, and MuJoCo's
        warm start carries that into every later contact (the lean world's ``reset`` is exact)."""
        return False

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

