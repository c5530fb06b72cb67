"""Forward kinematics: one joint moves its child the way the fact sheet's axis says."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.robot import build_robot
from nao_lab.robot.kinematics import axis_angle, body_poses


def test_zero_pose_is_the_model():
    r = build_robot(0)
    poses = body_poses(r, np.zeros(len(r.joints)))
    for b in r.bodies:
        assert poses[b.name][0] == pytest.approx(b.centre)
        assert poses[b.name][1] == pytest.approx(np.eye(3))


def test_knee_bends_the_shank_backwards():
    """SimSpark knees bend negative: the shank swings back (-x) and up."""
    r = build_robot(0)
    q = np.zeros(len(r.joints))
    q[r.joint_names.index("llj4")] = np.radians(-60)
    shank = body_poses(r, q)["lshank"][0]
    assert shank[0] < r.body["lshank"].centre[0] - 0.02
    assert shank[2] > r.body["lshank"].centre[2] + 0.01


def test_shoulder_pitch_positive_raises_the_arm():
    r = build_robot(0)
    q = np.zeros(len(r.joints))
    q[r.joint_names.index("raj1")] = np.radians(90)
    lower = body_poses(r, q)["rlowerarm"][0]
    assert lower[2] > r.body["rlowerarm"].centre[2] + 0.1  # arm points up


def test_axis_angle_is_right_handed():
    assert axis_angle(np.array([0, 0, 1.0]), np.pi / 2) @ np.array([1, 0, 0]) == pytest.approx([0, 1, 0])
