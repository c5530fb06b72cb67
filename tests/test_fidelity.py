"""``make fidelity`` in short, so that a physics change that breaks it fails CI: the faithful
preset stands as the server does and FC Portugal's r0 back get-up stands in replay."""

from __future__ import annotations

import pytest

from nao_lab.config import preset
from nao_lab.fidelity import measure
from tests.conftest import ROOT, shared_file


def test_the_faithful_preset_replays_the_stand_and_the_r0_back_get_up():
    folder = shared_file("reference", "simspark_traces", "r0_stand.csv").parent
    results = measure(preset("sim", "pybullet"), types=[0], experiments=("stand", "getup_back"), folder=folder)
    stand, getup = results["stand"]["r0"], results["getup_back"]["r0"]
    # bench/fidelity.json: head +1.0 mm, joints 0.03 deg; the back get-up stands, head RMS 0.012 / 0.008 m
    assert abs(stand["head_height_error_m"]) < 0.003 and stand["joint_rms_deg"] < 0.1
    assert getup["server_stands"]
    for start in ("from_fall", "from_getup_zero"):
        assert getup[start]["stands"], start
        assert getup[start]["head_rms_m"] == pytest.approx(0.01, abs=0.01), start


def test_mujoco_replays_the_stand_both_r0_get_ups_and_the_servers_ball():
    """sim=mujoco (the server's contact law at its step): bench/fidelity.json's figures, loosely."""
    folder = shared_file("reference", "simspark_traces", "r0_ball_contact.json").parent
    results = measure(preset("sim", "mujoco"), types=[0], experiments=("stand", "getup_back", "getup_front", "ball"),
                      folder=folder)
    assert abs(results["stand"]["r0"]["head_height_error_m"]) < 0.001  # 0.1 mm measured
    for side in ("getup_back", "getup_front"):
        g = results[side]["r0"]
        assert g["server_stands"] and g["from_fall"]["stands"], side
        assert g["from_fall"]["head_rms_m"] < 0.02, side  # 0.006-0.007 m measured
    ball = results["ball"]["r0"]
    assert abs(ball["rest_height_m"][0] - ball["rest_height_m"][1]) < 0.0005
    for ours, server in zip(*ball["drop_apex_m"]):
        assert ours == pytest.approx(server, abs=0.005)  # bounces within 1 mm measured
    for r in ball["rollout"]:
        assert r["distance_m"][0] == pytest.approx(r["distance_m"][1], rel=0.06)  # 0.96-0.97 measured
    # the fitted ball-robot contact (conf/sim/mujoco.yaml): the shots that bounce on the server
    # rebound within 10% (2-3% measured); the server's own mix was 36% slow at 2 m/s
    for shot in ball["foot"][1:]:
        assert shot["rebound_mps"][0] == pytest.approx(shot["rebound_mps"][1], rel=0.10), shot["v_shot_mps"]


def test_the_servers_mix_of_the_ball_contact_misses_the_foot_shots():
    """The fit is needed: MuJoCo with the server's own ball-robot parameters (``BEFORE``: what
    older artefacts were made with) rebounds the 2 m/s shot over 30% slow."""
    from dataclasses import replace

    from nao_lab.fidelity import _rest_height, foot_shots
    from nao_lab.robot import build_robot
    from nao_lab.sim.engines import make_backend
    from nao_lab.sim.mujoco_backend import MujocoSettings
    from nao_lab.sim.referee import RefereeSettings
    from nao_lab.sim.simulator import ServerSettings, Simulator
    import json

    ref = json.loads(shared_file("reference", "simspark_traces", "r0_ball_contact.json").read_text())
    server_mix = MujocoSettings(**MujocoSettings.BEFORE)
    assert replace(preset("sim", "mujoco"), ball_robot_erp=0.55, ball_robot_cfm=0.02505, ball_robot_slip=0.3025,
                   ball_robot_bounce=0.8) == server_mix
    robot = build_robot(0)
    sim = Simulator(robot, make_backend(robot, server_mix, ball=True), RefereeSettings(penalty="off"), ServerSettings())
    sim.reset("standing_bent_knees")
    two = foot_shots(sim, ref, _rest_height(sim))[1]
    assert two["rebound_mps"][0] < 0.7 * two["rebound_mps"][1]  # 0.48 against 0.76 m/s measured


def test_mujoco_stands_fc_portugals_r0_get_ups_closed_loop():
    """FC Portugal's r0 get-ups as on the server (experiment=fcp_getup), from our own fall, no noise;
    in a fresh interpreter, as ``make fidelity`` runs it (it composes the config itself)."""
    import json
    import subprocess
    import sys

    shared_file("fcp", "behaviors", "slot", "r0", "Get_Up_Front.xml")
    code = ("import json; from nao_lab.fidelity import closed_loop_getups; "
            "print(json.dumps(closed_loop_getups('mujoco', [], types=[0], trials=2)['r0']))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    r0 = json.loads(out.stdout.strip().splitlines()[-1])
    assert r0["back"]["noiseless_stands"] and r0["front"]["noiseless_stands"]


def test_mujoco_kicks_the_ball_with_fc_portugals_r0_kick_closed_loop():
    """FC Portugal's r0 Kick_Motion from the server trace's start, closed loop without noise, on
    the fitted contact: it touches the ball and sends it within 30% of the server's 1.62 m
    (1.66 m measured); the server's long kick is played too (it falls here: README)."""
    shared_file("fcp", "behaviors", "slot", "r0", "Kick_Motion.xml")
    from nao_lab.fidelity import closed_loop_kicks

    c = closed_loop_kicks("mujoco", [], types=[0], trials=1)
    r0 = c["fcp"]["r0"]
    assert r0["noiseless_touch"] == {"rfoot": 1}
    assert r0["distance_ratio"] == pytest.approx(1.0, abs=0.3)
    assert c["long"]["server_distance_m"] == pytest.approx(5.28, abs=0.01) and c["long"]["noiseless_distance_m"] > 0
    # our committed MuJoCo kick against its own run on the server (2.87 m, -1.2 deg, standing):
    # 2.41 m, -1.6 deg measured, the right foot's touch (it falls here after the kick)
    ours = c["ours"]
    assert ours["noiseless_touch"] == {"rfoot": 1} and ours["server_distance_m"] == pytest.approx(2.87, abs=0.01)
    assert ours["distance_ratio"] == pytest.approx(1.0, abs=0.2)
    assert abs(ours["noiseless_direction_deg"] - ours["server_direction_deg"]) < 10


def test_mujoco_replays_our_kicks_server_run_open_loop():
    """The server's recorded commands of our committed kick (experiments/kick/server, a project
    file: no shared folder needed) sent open loop on MuJoCo: the ball within 20% and 10 degrees
    of where the server sent it (0.84, -0.4 deg measured); pybullet misses it (0.03)."""
    r = measure(preset("sim", "mujoco"), types=[0], experiments=("kick_ours",))["kick_ours"]["r0"]
    assert r["server_distance_m"] == pytest.approx(2.87, abs=0.01) and not r["server_fell"]
    assert r["distance_ratio"] == pytest.approx(1.0, abs=0.2)
    assert abs(r["ours_direction_deg"] - r["server_direction_deg"]) < 10
    assert r["ours_ball_speed_max_mps"] == pytest.approx(r["server_ball_speed_max_mps"], rel=0.15)  # 3.45 / 3.24
