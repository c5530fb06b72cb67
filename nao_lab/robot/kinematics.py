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


class ChainKernel:
    """Compiled forward kinematics and body velocities for one robot (the simulator's hot path).

    From joint angles and speeds plus the torso's pose and velocity, gives the world pose of
    chosen bodies and the speed of the fastest body, without asking the engine for link
    states (one compiled call instead of an engine query and a dozen small numpy steps).
    ``tests/sim`` checks it against pybullet's own link states.
    """

    def __init__(self, robot: RobotModel, bodies: tuple[str, ...]) -> None:
        names = [b.name for b in robot.bodies]
        self.parent = np.array([names.index(j.parent) for j in robot.joints], np.int64)
        self.child = np.array([names.index(j.child) for j in robot.joints], np.int64)
        self.anchor = np.array([j.anchor for j in robot.joints])
        self.axis = np.array([j.axis for j in robot.joints])
        self.centre = np.array([b.centre for b in robot.bodies])
        self.wanted = np.array([names.index(b) for b in bodies], np.int64)
        n = len(names)
        self._R = np.empty((n, 3, 3))
        self._d = np.empty((n, 3))
        self._w = np.empty((n, 3))
        self._v = np.empty((n, 3))
        self.pos = np.empty((len(bodies), 3))
        self.rot = np.empty((len(bodies), 3, 3))

    def __call__(self, q, qd, torso_pos, torso_rot, torso_lin, torso_ang) -> float:
        """Fills ``pos`` and ``rot`` of the wanted bodies; returns the fastest body's speed (m/s)."""
        return _chain(q, qd, torso_pos, torso_rot, torso_lin, torso_ang, self.parent, self.child,
                      self.anchor, self.axis, self.centre, self.wanted, self._R, self._d, self._w, self._v,
                      self.pos, self.rot)


from numba import njit  # noqa: E402  (kept next to its only user)


@njit(cache=True)
def _chain(q, qd, tp, tR, tv, tw, parent, child, anchor, axis, centre, wanted, R, d, w, v, out_pos, out_rot):
    """Per body: R, d (x_world = R x_model + d), angular velocity w and centre velocity v.

    Scalars only inside the loop: small-array allocations would cost more than the maths.
    """
    for i in range(3):
        for k in range(3):
            R[0, i, k] = tR[i, k]
        d[0, i] = tp[i]
        w[0, i] = tw[i]
        v[0, i] = tv[i]
    fastest = tv[0] * tv[0] + tv[1] * tv[1] + tv[2] * tv[2]
    for j in range(q.shape[0]):
        p, c = parent[j], child[j]
        x, y, z = axis[j, 0], axis[j, 1], axis[j, 2]
        co, si = np.cos(q[j]), np.sin(q[j])
        C = 1.0 - co
        j00, j01, j02 = co + x * x * C, x * y * C - z * si, x * z * C + y * si
        j10, j11, j12 = y * x * C + z * si, co + y * y * C, y * z * C - x * si
        j20, j21, j22 = z * x * C - y * si, z * y * C + x * si, co + z * z * C
        a0, a1, a2 = anchor[j, 0], anchor[j, 1], anchor[j, 2]
        c0, c1, c2 = centre[c, 0], centre[c, 1], centre[c, 2]
        e0, e1, e2 = centre[p, 0], centre[p, 1], centre[p, 2]
        for i in range(3):
            # the child's rotation: R_c = R_p J (the anchor stays where the parent has it)
            r0, r1, r2 = R[p, i, 0], R[p, i, 1], R[p, i, 2]
            R[c, i, 0] = r0 * j00 + r1 * j10 + r2 * j20
            R[c, i, 1] = r0 * j01 + r1 * j11 + r2 * j21
            R[c, i, 2] = r0 * j02 + r1 * j12 + r2 * j22
        aw0 = R[p, 0, 0] * a0 + R[p, 0, 1] * a1 + R[p, 0, 2] * a2 + d[p, 0]
        aw1 = R[p, 1, 0] * a0 + R[p, 1, 1] * a1 + R[p, 1, 2] * a2 + d[p, 1]
        aw2 = R[p, 2, 0] * a0 + R[p, 2, 1] * a1 + R[p, 2, 2] * a2 + d[p, 2]
        d[c, 0] = aw0 - (R[c, 0, 0] * a0 + R[c, 0, 1] * a1 + R[c, 0, 2] * a2)
        d[c, 1] = aw1 - (R[c, 1, 0] * a0 + R[c, 1, 1] * a1 + R[c, 1, 2] * a2)
        d[c, 2] = aw2 - (R[c, 2, 0] * a0 + R[c, 2, 1] * a1 + R[c, 2, 2] * a2)
        ax0 = R[p, 0, 0] * x + R[p, 0, 1] * y + R[p, 0, 2] * z
        ax1 = R[p, 1, 0] * x + R[p, 1, 1] * y + R[p, 1, 2] * z
        ax2 = R[p, 2, 0] * x + R[p, 2, 1] * y + R[p, 2, 2] * z
        # centres in the world
        cp0 = R[p, 0, 0] * e0 + R[p, 0, 1] * e1 + R[p, 0, 2] * e2 + d[p, 0]
        cp1 = R[p, 1, 0] * e0 + R[p, 1, 1] * e1 + R[p, 1, 2] * e2 + d[p, 1]
        cp2 = R[p, 2, 0] * e0 + R[p, 2, 1] * e1 + R[p, 2, 2] * e2 + d[p, 2]
        cc0 = R[c, 0, 0] * c0 + R[c, 0, 1] * c1 + R[c, 0, 2] * c2 + d[c, 0]
        cc1 = R[c, 1, 0] * c0 + R[c, 1, 1] * c1 + R[c, 1, 2] * c2 + d[c, 1]
        cc2 = R[c, 2, 0] * c0 + R[c, 2, 1] * c1 + R[c, 2, 2] * c2 + d[c, 2]
        # the anchor moves with the parent; the child adds qd about the joint's world axis
        s0, s1, s2 = aw0 - cp0, aw1 - cp1, aw2 - cp2
        va0 = v[p, 0] + w[p, 1] * s2 - w[p, 2] * s1
        va1 = v[p, 1] + w[p, 2] * s0 - w[p, 0] * s2
        va2 = v[p, 2] + w[p, 0] * s1 - w[p, 1] * s0
        w[c, 0] = w[p, 0] + qd[j] * ax0
        w[c, 1] = w[p, 1] + qd[j] * ax1
        w[c, 2] = w[p, 2] + qd[j] * ax2
        t0, t1, t2 = cc0 - aw0, cc1 - aw1, cc2 - aw2
        v[c, 0] = va0 + w[c, 1] * t2 - w[c, 2] * t1
        v[c, 1] = va1 + w[c, 2] * t0 - w[c, 0] * t2
        v[c, 2] = va2 + w[c, 0] * t1 - w[c, 1] * t0
        s = v[c, 0] * v[c, 0] + v[c, 1] * v[c, 1] + v[c, 2] * v[c, 2]
        if s > fastest or s != s:  # NaN propagates as the fastest
            fastest = s
    for m in range(wanted.shape[0]):
        b = wanted[m]
        for i in range(3):
            out_pos[m, i] = R[b, i, 0] * centre[b, 0] + R[b, i, 1] * centre[b, 1] + R[b, i, 2] * centre[b, 2] + d[b, i]
            for k in range(3):
                out_rot[m, i, k] = R[b, i, k]
    return np.sqrt(fastest)
