"""The league's 2026 server run by nao-lab: it starts on free ports, steps a T1 in sync mode, and
never outlives the process that started it (real processes, the real server from .venv/league)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from nao_lab.robot import robot_of
from nao_lab.sim.league_link import InProcessLink, Layout, LeagueDied, LeanLink, ServerLink
from nao_lab.sim.league_server import LeagueServer
from nao_lab.sim.sexp import ProtocolError, parse
from tests.conftest import needs_league_server as needs_server


def test_s_expressions_parse_into_nested_atoms():
    assert parse(b"(time (now 88.73))(HJ (n q_hj1)(ax -0.5)(vx 0.0))") == [
        [b"time", [b"now", b"88.73"]], [b"HJ", [b"n", b"q_hj1"], [b"ax", b"-0.5"], [b"vx", b"0.0"]]]
    for bad in (b"(time (now 1)", b"(a))"):
        with pytest.raises(ProtocolError):
            parse(bad)


def _running(pid: int) -> bool:
    """A live process (a zombie that no one reaped holds no port and runs nothing)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@needs_server
def test_a_t1_joins_and_is_stepped_one_cycle_per_reply():
    with LeagueServer() as server:
        agent = server.agent("T1")
        layout = Layout.of(robot_of("T1"))  # every joint of the MJCF, named as the perception names them
        first = layout.perception(agent.read())
        times = [first[layout.slices["time"]][0]]
        for _ in range(25):
            agent.act()
            times.append(layout.perception(agent.read())[layout.slices["time"]][0])
        agent.close()
        pid = server.pid
    assert np.isfinite(first[layout.slices["q"]]).all() and len(layout.joints) == 23  # all 23 perceived
    assert 0.6 < first[layout.slices["pos"]][2] < 0.75  # the T1's torso where its model puts it (0.6735 m)
    steps = [b - a for a, b in zip(times, times[1:])]  # each time rounded to 10 ms by the server
    assert all(0.005 < d < 0.035 for d in steps) and times[-1] - times[0] == pytest.approx(0.5, abs=0.011)
    assert not _running(pid)


@needs_server
def test_two_servers_side_by_side_take_their_own_ports():
    with LeagueServer() as a, LeagueServer() as b:
        ports = {a.agent_port, a.monitor_port, b.agent_port, b.monitor_port}
        assert len(ports) == 4 and a.alive() and b.alive(), (list(a.output), list(b.output))
        for server in (a, b):
            agent = server.agent("T1")
            agent.perceive()
            agent.close()


OWNER = """
import sys, time
from nao_lab.sim.league_link import InProcessLink, LeanLink, ServerLink
link = {"server": ServerLink, "in-process": InProcessLink, "lean": LeanLink}[sys.argv[1]]("T1")
link.perceive()
print(link.pids[0], flush=True)
time.sleep(600)
"""


@needs_server
@pytest.mark.parametrize("kind", ["server", "in-process", "lean"])
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_no_league_world_outlives_the_process_that_started_it(sig, kind):
    owner = subprocess.Popen([sys.executable, "-c", OWNER, kind], stdout=subprocess.PIPE, text=True)
    try:
        pid = int(owner.stdout.readline())
        assert _running(pid)
        owner.send_signal(sig)
        owner.wait(10)
        deadline = time.monotonic() + 10
        while _running(pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not _running(pid)
    finally:
        if owner.poll() is None:
            owner.kill()


@needs_server
@pytest.mark.parametrize("kind", [ServerLink, InProcessLink, LeanLink])
def test_a_league_world_that_dies_is_one_error_that_says_so(kind):
    with kind("T1") as link:
        reply = np.zeros((5, len(link.layout.joints))) if kind is LeanLink else b""
        link.perceive()
        link.act(reply)
        link.perceive()
        os.kill(link.pids[0], signal.SIGKILL)
        with pytest.raises(LeagueDied, match="stopped"):
            for _ in range(3):  # the reply may still go out: the next perception cannot come
                link.act(reply)
                link.perceive()
