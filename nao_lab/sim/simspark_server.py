"""The NAO's league server, rcssserver3d 0.7.3 (SimSpark), run by nao-lab: the judge of a NAO skill.

nao-lab does not build it: ``../shared/simspark/build.sh`` does (about 10 minutes, as root on Debian;
``make simspark`` runs it into ``.venv/simspark``), with the settings nao-lab's measurements use
(sync mode, no real time, no referee, ground truth in the vision; its ``patches/03``).
``SimsparkServer`` finds a build, starts one server on two free ports (agent, monitor) with a home
of its own (the server copies its scripts into ``$HOME/.simspark`` and prefers that copy on its next
start, so a shared home could run stale settings), waits until it listens, and stops it on
``close()``. It is its own session (a terminal's Ctrl-C is the run's) and dies with the process that
started it however that process ends (Linux's parent-death signal), so no server outlives its run.
``SimsparkAgent`` is the robot's connection, ``SimsparkMonitor`` the trainer's (placements) and the
monitor stream (the bodies' poses, which the agent's perception does not carry).
"""

from __future__ import annotations

import os
import queue
import shutil
import socket
import subprocess
import tempfile
import threading
import time
from collections import deque
from pathlib import Path

from nao_lab.errors import NaoLabError, WorldDied
from nao_lab.parent_death import kill_me_with_my_parent
from nao_lab.paths import ROOT
from nao_lab.sim.league_server import free_port, stop
from nao_lab.sim.sexp import frame, read_frame

BUILD_HINT = ("build it with `make simspark` (../shared/simspark/build.sh into .venv/simspark, about 10 min, as root "
              "on Debian), or name a build with sim.root=<its ROOT> or SIMSPARK_ROOT")
MONITOR_STEP = 0.02  # s: a monitor message (and a trainer command's turn) every cycle, so every cycle's poses are known


class SimsparkDied(WorldDied):
    """The server stopped answering: the trial is retried on a new one."""


def candidates(root: str | None) -> list[Path]:
    """Where a build may be, in the order looked: ``sim.root``, ``$SIMSPARK_ROOT``, ``make simspark``'s,
    build.sh's default (``$TMPDIR/simspark``); each a build's ROOT or an install prefix."""
    if root:
        return [Path(root).expanduser()]
    found = [Path(os.environ["SIMSPARK_ROOT"])] if os.environ.get("SIMSPARK_ROOT") else []
    return found + [ROOT / ".venv" / "simspark", Path(tempfile.gettempdir()) / "simspark"]


def find_server(root: str | None = None) -> tuple[Path, Path | None]:
    """(the rcssserver3d program, its install prefix or None for one on the PATH), or one line saying how to get it."""
    for place in candidates(root):
        for prefix in (place / "install", place):
            program = prefix / "bin" / "rcssserver3d"
            if program.is_file() and os.access(program, os.X_OK):
                return program, prefix
    if not root:
        on_path = shutil.which("rcssserver3d")
        if on_path:
            return Path(on_path), None
    where = f"sim.root={root}" if root else ", ".join(str(p) for p in candidates(None)) + " or the PATH"
    raise NaoLabError(f"rcssserver3d (the NAO's league server) is not built: not in {where}; {BUILD_HINT}")


class SimsparkServer:
    """One running rcssserver3d on free ports, its own home, gone with its run."""

    def __init__(self, root: str | None = None, start_timeout: float = 60.0, attempts: int = 3) -> None:
        program, prefix = find_server(root)
        self.proc: subprocess.Popen | None = None
        self.home: str | None = None
        self.output: deque[str] = deque(maxlen=50)  # the server's last lines, for an error's message
        for _ in range(attempts):
            self.agent_port, self.monitor_port = free_port(), free_port()
            if self.agent_port == self.monitor_port:
                continue
            if self._start(program, prefix, start_timeout):
                return
            clash = any("Address already in use" in line or "bind" in line.lower() for line in self.output)
            self.close()
            if not clash:
                break
        tail = " | ".join(list(self.output)[-3:]) or "no output"
        raise NaoLabError(f"rcssserver3d did not start ({tail})")

    def _start(self, program: Path, prefix: Path | None, timeout: float) -> bool:
        self.home = tempfile.mkdtemp(prefix="rcssserver3d-")
        env = dict(os.environ, HOME=self.home, SPARK_MONITOR_STEP=str(MONITOR_STEP))
        if prefix is not None:  # a build's libraries are not on the loader's path
            libs = [str(prefix / "lib" / "simspark"), str(prefix / "lib" / "rcssserver3d")]
            env["LD_LIBRARY_PATH"] = ":".join(libs + [p for p in [os.environ.get("LD_LIBRARY_PATH")] if p])
            env["PATH"] = f"{prefix / 'bin'}:{os.environ.get('PATH', '')}"
        self.proc = subprocess.Popen(
            [str(program), "--agent-port", str(self.agent_port), "--server-port", str(self.monitor_port)],
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
            env=env, cwd=self.home, start_new_session=True, preexec_fn=kill_me_with_my_parent)
        ended: queue.Queue[None] = queue.Queue()

        def pump(stream) -> None:  # keeps reading, so a chatty server never blocks on a full pipe
            for line in stream:
                self.output.append(line.rstrip())
            ended.put(None)

        threading.Thread(target=pump, args=(self.proc.stdout,), daemon=True).start()
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                try:
                    ended.get(timeout=1.0)  # its last lines
                except queue.Empty:
                    pass
                self.output.append(f"exit code {self.proc.returncode}")
                return False
            if _listening(self.agent_port) and _listening(self.monitor_port):
                return True
            time.sleep(0.05)
        self.output.append(f"not listening after {timeout:.0f} s")
        return False

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc is not None else None

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def close(self) -> None:
        if self.proc is not None:
            stop(self.proc)
            self.proc = None
        if self.home is not None:
            shutil.rmtree(self.home, ignore_errors=True)
            self.home = None

    def __enter__(self) -> "SimsparkServer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _listening(port: int) -> bool:
    """Does something accept on ``port`` (probed by a connection closed at once)?"""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.settimeout(0.5)
        return s.connect_ex(("127.0.0.1", port)) == 0


class _Stream:
    """A framed TCP connection to the server; a lost one raises ``SimsparkDied``."""

    def __init__(self, port: int, timeout: float, what: str) -> None:
        self.what = what
        try:
            self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        except OSError as err:
            raise SimsparkDied(f"rcssserver3d refused the {what} connection ({err})") from None
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def send(self, body: bytes) -> None:
        try:
            self.sock.sendall(frame(body))
        except OSError as err:
            raise SimsparkDied(f"rcssserver3d stopped answering on the {self.what} port ({err})") from None

    def read(self) -> bytes:
        try:
            return read_frame(self.sock)
        except (OSError, ConnectionError, ValueError) as err:
            raise SimsparkDied(f"rcssserver3d stopped answering on the {self.what} port ({err})") from None

    def close(self) -> None:
        self.sock.close()


class SimsparkAgent(_Stream):
    """One NAO on the server (sync mode): ``(scene ...)``, ``(init ...)``, then a perception in and a
    reply ending in ``(syn)`` out each cycle."""

    def __init__(self, port: int, robot_type: int, team: str = "naolab", unum: int = 1, timeout: float = 30.0) -> None:
        super().__init__(port, timeout, "agent")
        self.send(f"(scene rsg/agent/nao/nao_hetero.rsg {robot_type})".encode())
        self.read()
        self.send(f"(init (unum {unum})(teamname {team}))".encode())
        self.first = self.read()

    def act(self, commands: bytes) -> bytes:
        """This cycle's reply (effector commands, then ``(syn)``) and the next cycle's perception."""
        self.send(commands + b"(syn)")
        return self.read()


class SimsparkMonitor(_Stream):
    """The monitor port: trainer commands out, and the monitor stream in (a message per cycle at
    ``MONITOR_STEP``, sent after the cycle's physics step), read by a thread of its own so an unread
    stream never stalls the server; ``latest()`` is the newest message and its count."""

    def __init__(self, port: int, timeout: float = 30.0) -> None:
        super().__init__(port, timeout, "monitor")
        self.sock.settimeout(None)
        self._cond = threading.Condition()
        self._messages: deque[bytes] = deque(maxlen=4)
        self.count = 0
        self.lost: str | None = None
        threading.Thread(target=self._drain, daemon=True).start()

    def _drain(self) -> None:
        try:
            while True:
                msg = read_frame(self.sock)
                with self._cond:
                    self._messages.append(msg)
                    self.count += 1
                    self._cond.notify_all()
        except (OSError, ConnectionError, ValueError) as err:
            with self._cond:
                self.lost = str(err) or type(err).__name__
                self._cond.notify_all()

    def wait_for(self, count: int, timeout: float = 10.0) -> list[bytes]:
        """The messages since the ``count``-th (at least one: waits up to ``timeout`` s for it)."""
        with self._cond:
            if not self._cond.wait_for(lambda: self.count > count or self.lost is not None, timeout):
                raise SimsparkDied(f"rcssserver3d sent no monitor message within {timeout:.0f} s")
            if self.count <= count:
                raise SimsparkDied(f"rcssserver3d closed the monitor port ({self.lost})")
            new = min(self.count - count, len(self._messages))
            return list(self._messages)[-new:]

    def trainer(self, command: str) -> None:
        self.send(command.encode())
