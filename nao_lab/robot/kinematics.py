"""Forward kinematics of a ``RobotModel`` without a simulator.

Every body's pose is the rigid motion that carries its zero-pose placement to the current
one: a child is its parent's motion composed with a rotation by the joint angle about the
joint's anchor and axis (all given in the zero pose). FC Portugal's joint order lists
parents before children, so one pass suffices. Used for start poses, the referee's
allowances and tests; the simulator itself reports poses from the engine.
"""

from __future__ import annotations

import numpy as np

from nao_lab.robot.model import RobotModel


def axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix turning right-handedly by ``angle`` about the unit ``axis``."""
    x, y, z = axis
    c, s = np.cos(angle), np.sin(angle)
    C = 1 - c
    return np.array([
        [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
        [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
        [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
    ])


def body_poses(robot: RobotModel, q: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Each body's (centre, rotation) relative to the torso frame for joint angles ``q`` (rad, model order)."""
    motion = {robot.bodies[0].name: (np.eye(3), np.zeros(3))}  # x' = R x + d
    for j, angle in zip(robot.joints, q):
        Rp, dp = motion[j.parent]
        a = np.asarray(j.anchor)
        Rj = axis_angle(np.asarray(j.axis), angle)
        motion[j.child] = (Rp @ Rj, Rp @ (a - Rj @ a) + dp)
    return {b.name: (R @ np.asarray(b.centre) + d, R) for b in robot.bodies for R, d in [motion[b.name]]}


def box_corners(size, centre: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """The 8 corners of a box of full extents ``size`` at ``centre`` with rotation ``rot``."""
    half = np.asarray(size) / 2
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return centre + (signs * half) @ rot.T


def lowest_point(robot: RobotModel, q: np.ndarray, torso_rot: np.ndarray) -> float:
    """z of the lowest collider point (boxes, spheres, capsules) relative to the torso centre."""
    low = np.inf
    for name, (c, R) in body_poses(robot, q).items():
        b = robot.body[name]
        if not b.collider:
            continue
        c, R = torso_rot @ c, torso_rot @ R
        if b.shape == "box":
            low = min(low, box_corners(b.size, c, R)[:, 2].min())
        elif b.shape == "sphere":
            low = min(low, c[2] - b.size[0])
        else:  # capsule along its local z
            half = R[:, 2] * b.size[1] / 2
            low = min(low, min(c[2] + half[2], c[2] - half[2]) - b.size[0])
    return float(low)
