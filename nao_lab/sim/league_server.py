"""The league's 2026 server, RCSSServerMJ (``rcssservermj``, the ``rcsssmj`` package), run by nao-lab.

The server lives in an interpreter of its own, ``.venv/league`` (``league/requirements.txt``, made
by ``make setup`` / ``make test``): it pins MuJoCo 3.5.0, nao-lab 4.0.0. ``LeagueServer`` starts
one in sync mode without real time or rendering on two free ports (agent, monitor), waits until it
listens, and stops it on ``close()``; it is its own session (a terminal's Ctrl-C is the run's) and
dies with the process that started it, however that process ends (Linux's parent-death signal),
so no server outlives its run. ``LeagueAgent`` is one robot's connection: ``(init <model> <team>
<unum>)``, then a perception (``perceive``) and a reply ending in ``(syn)`` (``act``) each cycle.
"""

from __future__ import annotations

import os
import queue
import shutil
import socket
import subprocess
import tempfile
import threading
from collections import deque
from pathlib import Path

from nao_lab.errors import NaoLabError
from nao_lab.parent_death import kill_me_with_my_parent
from nao_lab.paths import LEAGUE_ENV
from nao_lab.sim.sexp import frame, parse, read_frame

READY = "Starting server... DONE!"  # the server's line once both ports listen


def server_command() -> Path:
    path = LEAGUE_ENV / "bin" / "rcssservermj"
    if not path.exists():
        raise NaoLabError(f"the league's 2026 server is not installed ({path} is absent): `make setup` installs "
                          f"it into .venv/league from league/requirements.txt")
    return path


def free_port() -> int:
    """A port no one listens on now (the server binds it a moment later; a clash is retried)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stop(proc: subprocess.Popen, grace: float = 5.0) -> None:
    """End a server process: asked first, killed if it has not gone within ``grace`` s."""
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(grace)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


class LeagueServer:
    """One running ``rcssservermj`` (sync, no real time, no render) on free ports."""

    def __init__(self, start_timeout: float = 60.0, attempts: int = 3) -> None:
        command = server_command()
        self.proc: subprocess.Popen | None = None
        self.monitor: socket.socket | None = None
        self.output: deque[str] = deque(maxlen=50)  # the server's last lines, for an error's message
        for attempt in range(attempts):
            self.agent_port, self.monitor_port = free_port(), free_port()
            if self.agent_port == self.monitor_port:
                continue
            if self._start(command, start_timeout):
                return
            clash = any("Address already in use" in line for line in self.output)
            self.close()
            if not clash:
                break
        tail = " | ".join(list(self.output)[-3:]) or "no output"
        raise NaoLabError(f"the league's server did not start ({tail})")

    def _start(self, command: Path, timeout: float) -> bool:
        # its own directory: the server writes console.log where it runs
        self.workdir = tempfile.mkdtemp(prefix="rcssservermj-")
        self.proc = subprocess.Popen(
            [str(command), "--sync", "--no-realtime", "--no-render", "--host", "127.0.0.1",
             "--aport", str(self.agent_port), "--mport", str(self.monitor_port)],
            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            env=dict(os.environ, PYTHONUNBUFFERED="1"), cwd=self.workdir, start_new_session=True,
            preexec_fn=kill_me_with_my_parent)
        lines: queue.Queue[str | None] = queue.Queue()

        def pump(stream) -> None:  # keeps reading, so a chatty server never blocks on a full pipe
            for line in stream:
                self.output.append(line.rstrip())
                lines.put(line.rstrip())
            lines.put(None)

        threading.Thread(target=pump, args=(self.proc.stdout,), daemon=True).start()
        self._lines = lines
        while True:
            try:
                line = lines.get(timeout=timeout)
            except queue.Empty:
                self.output.append(f"not listening after {timeout:.0f} s")
                return False
            if line is None:  # it exited
                self.output.append(f"exit code {self.proc.wait()}")
                return False
            if READY in line:
                return self._stepped(timeout)

    def _stepped(self, timeout: float) -> bool:
        """Connect the monitor (the trainer's channel: robot and ball placement) and wait for the
        simulation's first step, its first monitor message. Two faults of rcsssmj 0.2.1 decide
        this: the first robot to join a world never stepped kills its simulation thread (its audio
        engine's arrays are still empty), and so does a monitor that disconnects while the server
        writes to it (ConnectionResetError), so the monitor stays connected, read to the end by a
        thread of its own (a monitor that is not read would fill its socket and stall the server)."""
        try:
            self.monitor = socket.create_connection(("127.0.0.1", self.monitor_port), timeout=timeout)
        except OSError as err:
            self.output.append(f"no monitor connection ({err})")
            return False
        first = threading.Event()

        def drain(sock: socket.socket) -> None:
            try:
                while True:
                    read_frame(sock)
                    first.set()
            except (OSError, ConnectionError, ValueError):
                first.set()  # closed: the waiter looks at the process

        self.monitor.settimeout(None)
        threading.Thread(target=drain, args=(self.monitor,), daemon=True).start()
        if not first.wait(timeout) or not self.alive():
            self.output.append(f"no monitor message within {timeout:.0f} s")
            return False
        return True

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc is not None else None

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def agent(self, model: str = "T1", team: str = "naolab", unum: int = 1, timeout: float = 30.0) -> "LeagueAgent":
        return LeagueAgent(self.agent_port, model, team, unum, timeout)

    def command(self, text: bytes) -> None:
        """A trainer command on the monitor port (placed robot or ball, play mode)."""
        self.monitor.sendall(frame(text))

    def close(self) -> None:
        if self.proc is None:
            return
        stop(self.proc)  # the server first: a monitor closed under it is a crash (above)
        if self.monitor is not None:
            self.monitor.close()
            self.monitor = None
        shutil.rmtree(self.workdir, ignore_errors=True)
        self.proc = None

    def __enter__(self) -> "LeagueServer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class LeagueAgent:
    """One robot on the server: its perceptions in, its effector commands out, in step (sync mode)."""

    def __init__(self, port: int, model: str, team: str, unum: int, timeout: float) -> None:
        if not team.isalnum():  # the server drops a team name that is not one plain word
            raise ValueError(f"team={team!r}: letters and digits only")
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.sock.sendall(frame(f"(init {model} {team} {unum})".encode()))

    def read(self) -> bytes:
        """This cycle's perception as the server sent it (a server that stops answering raises ``TimeoutError``)."""
        return read_frame(self.sock)

    def perceive(self) -> list:
        """This cycle's perception, parsed."""
        return parse(self.read())

    def act(self, commands: bytes = b"") -> None:
        """This cycle's reply: ``commands`` (effector expressions), then ``(syn)``."""
        self.sock.sendall(frame(commands + b"(syn)"))

    def close(self) -> None:
        self.sock.close()
