"""The parametric gait: its leg kinematics, its parameters' checks, its encoding and its file."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.gait import NAMES, PARAM, GaitBehaviour, GaitEncoding, GaitPlayer, Legs, defaults
from nao_lab.robot import robot_of
from nao_lab.robot.kinematics import body_poses


def test_the_legs_solution_puts_the_ankle_where_asked_with_the_foot_flat():
    robot = robot_of(0)
    legs = Legs(robot)
    assert legs.thigh == pytest.approx(0.1201, abs=1e-3) and legs.shank == pytest.approx(0.1, abs=1e-3)
    hip_anchor = np.asarray(robot.joint["llj3"].anchor)
    ankle_anchor = np.asarray(robot.joint["llj5"].anchor)
    for x, z in ((0.0, 0.19), (0.05, 0.18), (-0.04, 0.2)):
        hip, knee, ankle = legs.solve(x, z)
        q = np.zeros(len(robot.joints))
        for name, v in (("llj3", hip), ("llj4", knee), ("llj5", ankle)):
            q[robot.joint_names.index(name)] = v
        poses = body_poses(robot, q)
        centre, rot = poses["lankle"]
        # the ankle anchor carried by the lankle body's motion: its zero-pose offset from the body's centre
        zero_centre = np.asarray(next(b.centre for b in robot.bodies if b.name == "lankle"))
        anchor = centre + rot @ (ankle_anchor - zero_centre)
        # the model's zero pose has the ankle 5 mm behind the hip: the solution is for the anchors' own line
        offset = ankle_anchor[0] - hip_anchor[0]
        assert anchor[0] - hip_anchor[0] == pytest.approx(x + offset, abs=0.006)
        assert hip_anchor[2] - anchor[2] == pytest.approx(z, abs=0.006)
        foot = poses["lfoot"][1]
        assert abs(foot[2, 0]) < 1e-9  # flat: the foot's x axis stays horizontal


def test_a_gait_with_an_unknown_or_out_of_range_parameter_is_one_line():
    with pytest.raises(ValueError, match="'stride' is not a gait parameter"):
        GaitBehaviour({"stride": 0.1})
    with pytest.raises(ValueError, match=r"period=5.0 must be within \[0.24, 1.2\] s"):
        GaitBehaviour({"period": 5.0})
    with pytest.raises(ValueError, match="step_length=nan"):
        GaitBehaviour({"step_length": float("nan")})
    assert GaitBehaviour({}).params == defaults()


def test_the_encoding_round_trips_and_searches_around_an_init_within_the_bounds():
    init = GaitBehaviour({"period": 0.4, "step_length": 0.1})
    enc = GaitEncoding(init, ("period", "step_length"), radius=0.1)
    assert enc.dimension == 2
    back = enc.decode(enc.initial())
    assert back["period"] == pytest.approx(0.4) and back["step_length"] == pytest.approx(0.1)
    lo, hi = enc.decode(np.zeros(2)), enc.decode(np.ones(2))
    span = PARAM["period"].upper - PARAM["period"].lower
    assert lo["period"] == pytest.approx(0.4 - 0.1 * span) and hi["period"] == pytest.approx(0.4 + 0.1 * span)
    assert hi["step_length"] == pytest.approx(0.1 + 0.1 * 0.2)
    assert lo["hip_height"] == init["hip_height"]  # not searched: the init's
    whole = GaitEncoding()
    assert whole.dimension == len(NAMES) and whole.decode(np.ones(len(NAMES)))["period"] == PARAM["period"].upper


def test_a_gait_file_round_trips_and_a_bad_one_is_one_line(tmp_path):
    g = GaitBehaviour({**defaults(), "period": 0.41234567891}, name="mine", description="a test",
                      recorded={"task.name": "walk", "sim.engine": "mujoco"})
    path = tmp_path / "g.xml"
    xml_io.save(g, path)
    back = xml_io.load_gait(path)
    assert back == g and back.recorded == g.recorded and xml_io.recorded(path)["sim.engine"] == "mujoco"
    with pytest.raises(xml_io.BehaviourFileError, match="a gait, not slots: play it with behaviour=gait"):
        xml_io.load(path)
    cases = {'<gait><param name="period" value="abc"/></gait>': "period='abc' is not a number",
             '<gait><param name="period" value="9"/></gait>': r"must be within \[0.24, 1.2\]",
             '<gait><slot delta="1"/></gait>': "expected <param",
             '<gait><param name="x" value="1"/></gait>': "'x' is not a gait parameter",
             '<behavior><slot delta="1"/></behavior>': "slots, not a gait",
             '<gait><param name="period" value="0.5"/>': "not XML"}
    for text, words in cases.items():
        path.write_text(text)
        with pytest.raises(xml_io.BehaviourFileError, match=words):
            xml_io.load_gait(path)


def test_the_player_starts_from_the_sensed_stance_and_steps_in_turn():
    robot = robot_of(0)
    g = GaitBehaviour({"period": 0.5, "ramp": 0.2, "step_length": 0.08})
    player = GaitPlayer(g, robot, 0.02)
    q0 = np.zeros(len(robot.joints))
    player.start(q0)
    first = player.targets(np.zeros(3))
    assert np.abs(first - q0).max() < 20  # a tenth of the way to the stance in the first cycle
    i = {n: robot.joint_names.index(n) for n in ("llj3", "rlj3", "llj4", "rlj4")}
    lifts = {"l": [], "r": []}
    for k in range(50):  # one second: two strides
        t = player.targets(np.zeros(3))
        lifts["l"].append(t[i["llj4"]])
        lifts["r"].append(t[i["rlj4"]])
    assert player.steps == 2
    # a swinging leg bends its knee more: the two knees' deepest bends come half a stride apart
    last = slice(25, 50)
    kl, kr = int(np.argmin(lifts["l"][last])), int(np.argmin(lifts["r"][last]))
    assert abs(abs(kl - kr) - 12.5) <= 2
    assert math.isclose(player.phase, 0.0, abs_tol=0.05) or math.isclose(player.phase, 1.0, abs_tol=0.05)
