"""The league's 2026 robots read from the installed server's MJCF (.venv/league)."""

from __future__ import annotations

import math

import pytest

from nao_lab.robot.league_robots import read_league_robot
from tests.conftest import needs_league_server

pytestmark = needs_league_server


@pytest.mark.parametrize("robot, hinges, mass", [("T1", 23, 31.6), ("K1", 22, 19.7)])
def test_each_hinge_has_its_protocol_names_range_and_torque(robot, hinges, mass):
    r = read_league_robot(robot)
    assert len(r.joints) == hinges and r.mass == pytest.approx(mass, abs=0.1)
    for j in r.joints:
        assert j.effector == j.perceptor[:-2] + "e" + j.perceptor[-1]  # the protocol's j -> e (llj4 -> lle4)
        assert j.range_rad[0] < j.range_rad[1] and j.max_torque > 0 and math.isclose(sum(a * a for a in j.axis), 1.0)
    knee = r.joint["llj4"]
    assert knee.mjcf == "Left_Knee_Pitch" and knee.range_rad[0] == 0.0 and knee.max_torque >= 40  # the XL/XXL class


@pytest.mark.parametrize("robot", ["T1", "K1"])
def test_the_mirror_map_pairs_left_and_right_and_its_signs_match_the_ranges(robot):
    r = read_league_robot(robot)
    sides = {p for p in r.mirror}
    assert sides == {j.perceptor for j in r.joints if j.perceptor[0] in "lr"} and len(sides) == 20
    for name, (twin, sign) in r.mirror.items():
        assert r.mirror[twin] == (name, sign)
        lo, hi = r.joint[name].range_rad
        assert sorted((sign * lo, sign * hi)) == pytest.approx(list(r.joint[twin].range_rad))
    assert r.mirror["llj2"][1] == -1 and r.mirror["llj3"][1] == -1 and r.mirror["llj4"][1] == 1  # roll, yaw, pitch


@pytest.mark.parametrize("robot, right, left_file", [("T1", "AR1", "AL1.STL"), ("K1", "Right_Arm_1", "Left_Arm_1.STL")])
def test_each_body_is_drawn_by_the_meshes_its_mjcf_names_the_right_side_mirrored(robot, right, left_file):
    r = read_league_robot(robot)
    assert r.bodies[0] == "torso" and set(r.masses) <= set(r.bodies)
    assert {v.body for v in r.visuals} <= set(r.bodies) and all(v.mesh.is_file() for v in r.visuals)
    # a right part drawn from its left twin's file, mirrored through the sagittal plane (read off the MJCF)
    (arm,) = [v for v in r.visuals if v.body == right]
    assert arm.mesh.name == left_file and arm.scale == (1.0, -1.0, 1.0)
    assert sum(v.scale == (1.0, 1.0, 1.0) for v in r.visuals) > len(r.visuals) / 2  # the rest as they are
