"""The NAO's league server, rcssserver3d, as an engine (``sim=simspark``): found or refused in one line,
its monitor stream read, and, where ../shared/simspark's build is here, a real server started on free
ports, a NAO placed, stepped and judged, and no server left behind by a run killed outright."""

from __future__ import annotations

import json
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
from tests.conftest import ROOT, cli_run
from tests.sim.test_league_server import _running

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
        assert p.head_pos[2] < 0.15 and p.torso_rot[2, 0] > 0.8  # on its back: its forward axis points up
        assert sim.pids and len(set(sim.pids)) == 1
    finally:
        pid = sim.pids[0] if sim.pids else None
        sim.close()
    assert pid is None or not _running(pid)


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


QUIET = ["evaluate.noise_joint=0", "evaluate.noise_command=0"]  # the starts still moved and turned (1 cm, 2 deg)


@needs_server
def test_the_committed_back_get_up_stands_on_the_server_as_the_servers_own_script_measured(tmp_path):
    """../shared/simspark's getup_server.py (nao-lab's procedure on the server): 16 of 16, 1.46 s."""
    run = cli_run([f"hydra.run.dir={tmp_path}", "mode=evaluate", "sim=simspark", "evaluate.trials=4",
                   f"behaviour.file={ROOT / 'experiments/getup/best_getup_a.xml'}", *QUIET])
    assert run.returncode == 0, run.stderr[-3000:]
    figures = json.loads((tmp_path / "evaluation.json").read_text())
    assert figures["trials"] == 4 and figures["success_rate"] == 1.0
    assert figures["duration_mean"] == pytest.approx(1.46, abs=0.03)


@needs_server
def test_a_kick_on_the_server_places_its_ball_and_measures_where_it_stopped(tmp_path):
    """The committed kick went 2.87 m standing on the server (experiments/kick/server/, the shared script)."""
    run = cli_run([f"hydra.run.dir={tmp_path}", "mode=evaluate", "sim=simspark", "task=kick", "evaluate.trials=2",
                   f"behaviour.file={ROOT / 'experiments/kick/best_kick.xml'}", *QUIET])
    assert run.returncode == 0, run.stderr[-3000:]
    figures = json.loads((tmp_path / "evaluation.json").read_text())
    assert figures["distance_mean"] == pytest.approx(2.87, rel=0.05) and figures["fall_rate"] == 0.0
    assert figures["touch_slot_counts"] == {"-1": 2}  # the server reports no contacts: not measured


@needs_server
def test_a_server_that_dies_is_one_line_and_its_trial_runs_again_on_a_new_one(caplog):
    import os

    from nao_lab.behaviours import xml_io
    from nao_lab.optimisers.evaluator import EvalJob, SerialEvaluator, WorldSpec
    from nao_lab.tasks.getup import GetUpSettings

    behaviour = xml_io.load(ROOT / "experiments/getup/best_getup_a.xml", build_robot(0))
    spec = WorldSpec(0, SimsparkSettings(), RefereeSettings(), ServerSettings(), GetUpSettings(fall="back"))
    ev = SerialEvaluator(spec)
    try:
        first = ev.evaluate([EvalJob(behaviour, 1)])[0]
        dead = ev.task.env.sim.pids[0]
        os.kill(dead, signal.SIGKILL)
        again = ev.evaluate([EvalJob(behaviour, 1)])[0]
        assert ev.task.env.sim.pids[0] != dead
    finally:
        ev.close()
    assert first.success and again.success and not again.sim_failed
    died = [r.getMessage() for r in caplog.records if "rcssserver3d stopped answering" in r.getMessage()]
    assert len(died) == 1 and "a new world, the trial (seed 1) again" in died[0]


@needs_server
def test_a_run_on_the_server_killed_outright_leaves_no_server_behind(tmp_path):
    """kill -9 of a mode=evaluate sim=simspark run whose two workers each play on a server of their own."""
    import psutil

    proc = subprocess.Popen([sys.executable, "-m", "nao_lab.cli", f"hydra.run.dir={tmp_path}", "mode=evaluate",
                             "sim=simspark", f"behaviour.file={ROOT / 'experiments/getup/best_getup_a.xml'}",
                             "evaluate.trials=200", "evaluate.workers=2"], cwd=ROOT, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        def living(p) -> bool:  # a server that ended as it was listed (one that failed to start, restarted) is not one
            try:
                return p.is_running() and p.status() not in (psutil.STATUS_ZOMBIE, psutil.STATUS_DEAD)
            except psutil.Error:
                return False

        deadline = time.time() + 120
        servers = []
        while time.time() < deadline and len(servers) < 2:
            time.sleep(0.2)
            try:
                servers = [p for p in psutil.Process(proc.pid).children(recursive=True)
                           if "rcssserver3d" in p.name() and living(p)]
            except psutil.Error:
                servers = []
        assert len(servers) == 2, "two servers, one a worker"
        everything = psutil.Process(proc.pid).children(recursive=True)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
        _, alive = psutil.wait_procs(everything, timeout=15)
        assert [p for p in alive if p.is_running() and p.status() != psutil.STATUS_ZOMBIE] == []
    finally:
        if proc.poll() is None:
            proc.kill()
