"""The NAO's league server, rcssserver3d, as an engine (``sim=simspark``): found or refused in one line,
its monitor stream read, and, where ../shared/simspark's build is here, a real server started on free
ports, a NAO placed, stepped and judged, and no server left behind by a run killed outright."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from nao_lab.errors import NaoLabError
from nao_lab.robot.model import build_robot
from nao_lab.sim import simspark_server
from nao_lab.sim.engines import check_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simspark_server import SimsparkServer, find_server
from nao_lab.sim.simspark_sim import SimsparkSettings, SimsparkSimulator, _Monitor
from nao_lab.sim.simulator import ServerSettings

try:
    find_server()
    BUILT = True
except NaoLabError:
    BUILT = False
needs_server = pytest.mark.skipif(not BUILT, reason="rcssserver3d is not built here (make simspark, "
                                                    "../shared/simspark/build.sh): the server's own tests skip")


def test_an_absent_server_is_one_line_saying_how_to_build_it(tmp_path, monkeypatch):
    monkeypatch.setattr(simspark_server, "candidates", lambda root: [tmp_path / "nothing"])
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(NaoLabError, match=r"not built.*make simspark"):
        check_robot(build_robot(0), SimsparkSettings())  # before any world or worker
    with pytest.raises(NaoLabError, match=r"sim.root=.*nowhere"):
        find_server(str(tmp_path / "nowhere"))


def test_a_build_is_found_by_its_root_or_its_prefix(tmp_path):
    program = tmp_path / "install" / "bin" / "rcssserver3d"
    program.parent.mkdir(parents=True)
    program.write_text("#!/bin/sh\n")
    program.chmod(0o755)
    assert find_server(str(tmp_path)) == (program, tmp_path / "install")
    assert find_server(str(tmp_path / "install")) == (program, tmp_path / "install")


def test_the_settings_refuse_another_engine_and_a_bad_timeout():
    with pytest.raises(ValueError, match="rcssserver3d"):
        SimsparkSettings(engine="mujoco")
    with pytest.raises(ValueError, match="start_timeout"):
        SimsparkSettings(start_timeout=0.0)


def test_a_lying_start_is_refused_in_one_line_before_any_server():
    sim = SimsparkSimulator(build_robot(0), SimsparkSettings(), RefereeSettings(), ServerSettings())
    with pytest.raises(NaoLabError, match="trainer cannot lay"):
        sim.reset("lying_face_up")
    assert sim.pids == []


def _slt(m: np.ndarray) -> bytes:
    return b"(SLT " + b" ".join(b"%g" % v for v in m.T.ravel()) + b")"


def test_the_torso_is_the_transform_above_its_mesh_through_whole_scenes_and_updates():
    # the shape of the monitor's scene: a field node, then the robot's AgentAspect (the torso), a
    # Transform that only turns the mesh, the mesh; an update sends a node's SLT only if it changed
    torso = np.eye(4)
    torso[:3, 3] = (-12.0, 0.0, 0.35)
    turn = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])
    whole = (b"((time 0))(RSG 0 1)((nd TRF " + _slt(np.eye(4)) + b" (nd SMN (load models/field.obj)))"
             b"(nd TRF " + _slt(torso) + b" (nd TRF " + _slt(turn) + b" (nd SMN (load models/naobody0.obj) (sSc 1 1 1)))"
             b" (nd TRF " + _slt(np.eye(4)) + b")))")
    scene = _Monitor(b"models/naobody0.obj")
    assert scene.torso() is None
    scene.feed(whole)
    assert np.allclose(scene.torso(), torso)
    moved = torso.copy()
    moved[:3, 3] = (-11.5, 0.2, 0.3)
    scene.feed(b"((time 1))(RDS 0 1)((nd)(nd " + _slt(moved) + b" (nd) (nd)))")
    assert np.allclose(scene.torso(), moved)
    scene.feed(b"((time 2))(RDS 0 1)((nd)(nd (nd) (nd)))")  # nothing changed: the last one stands
    assert np.allclose(scene.torso(), moved)


@needs_server
def test_two_servers_side_by_side_take_their_own_ports():
    with SimsparkServer() as a, SimsparkServer() as b:
        ports = {a.agent_port, a.monitor_port, b.agent_port, b.monitor_port}
        assert len(ports) == 4 and a.alive() and b.alive(), (list(a.output), list(b.output))


@needs_server
def test_a_nao_is_set_down_standing_and_falls_back_when_told():
    sim = SimsparkSimulator(build_robot(0), SimsparkSettings(), RefereeSettings(), ServerSettings())
    try:
        p = sim.reset("standing_zero")
        assert p.time == 0.0 and np.isfinite(p.q).all()
        assert 0.5 < p.head_pos[2] < 0.6 and p.torso_rot[2, 2] > 0.99  # upright, its head at its height
        assert abs(p.torso_pos[0] - (-12.0)) < 0.05 and abs(p.torso_rot[0, 0] - 1.0) < 0.01  # where, facing +x
        for _ in range(25):
            p = sim.step_targets(np.radians(p.q))
        assert p.head_pos[2] > 0.5 and p.time == pytest.approx(0.5)
        p = sim.reset("fall_back")
        assert p.head_pos[2] < 0.15 and p.torso_rot[2, 0] < -0.8  # on its back: the torso's x axis points down
        assert sim.pids and len(set(sim.pids)) == 1
    finally:
        pid = sim.pids[0] if sim.pids else None
        sim.close()
    assert pid is None or not _running(pid)


def _running(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


OWNER = """
import sys, time
from nao_lab.robot.model import build_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simspark_sim import SimsparkSettings, SimsparkSimulator
from nao_lab.sim.simulator import ServerSettings
sim = SimsparkSimulator(build_robot(0), SimsparkSettings(), RefereeSettings(), ServerSettings())
sim.reset("standing_zero")
print(sim.pids[0], flush=True)
time.sleep(600)
"""


@needs_server
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_no_server_outlives_the_process_that_started_it(sig):
    owner = subprocess.Popen([sys.executable, "-c", OWNER], stdout=subprocess.PIPE, text=True)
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
