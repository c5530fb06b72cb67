"""The self-collision referee: the 2019 rule, judged every cycle.

Two ways to judge a pair of collider boxes (the server checks only boxes: torso, upper and
lower arms, thighs, shanks, feet, type-4 toes; it skips thigh-torso, shank-thigh,
foot-shank and toe-foot of the same side):

- ``mode="penetration"``: the true penetration depth of the two boxes (the smallest
  overlap over the 15 separating axes, each normalised: exact for boxes). A foul when the
  depth exceeds ``tolerance`` (default 4 mm, the 2019 rule) *beyond the pair's resting
  overlap*: some pairs of the server's model overlap in ordinary poses (thigh and forearm
  by ~17 mm with the arms hanging), so each pair's allowance is its deepest overlap over
  ``allowance_poses`` (default: the zero pose and FC Portugal's arms-down Zero), computed
  once by forward kinematics. Pairs that do not overlap there get no allowance.
- ``mode="simspark"``: the server's own test (boxcollider.cpp) replicated: a pair collides
  unless some axis L of the 15 (edge cross products *not* normalised) has
  |T.L| + tolerance > sum of projected half extents; tolerance 0.04 m as the server loads.

Penalty: ``freeze`` as the server (every joint of the involved limbs commanded to speed 0
for ``frozen_time``, then immune for ``thaw_time``), ``record`` (fouls counted, nothing
frozen) or ``off`` (no checks, no cost). A foul is the onset of a colliding pair (it did not
collide the cycle before); ``Foul`` records time, pair and depth.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from itertools import combinations

import numpy as np

from nao_lab.robot.kinematics import body_poses
from nao_lab.robot.model import RobotModel
from nao_lab.settings import CONF, at_least, coerce_fields, defaults_from
from nao_lab.sim.poses import named_joint_angles
from nao_lab.sim._sat_kernel import judge_pairs

class RefereeMode(StrEnum):
    penetration = "penetration"  # the 2019 rule: true depth beyond the resting overlap
    simspark = "simspark"  # the server's own box test


class Penalty(StrEnum):
    freeze = "freeze"  # as the server: the involved limbs held
    record = "record"  # fouls counted, nothing frozen
    off = "off"  # no checks


@dataclass(frozen=True)
@defaults_from("referee/penetration")
class RefereeSettings:
    """Knobs of the self-collision referee: the ``referee`` group's schema, defaults from
    ``conf/referee/penetration.yaml`` (which documents each)."""

    mode: RefereeMode = CONF
    tolerance: float = at_least(CONF)  # m; simspark mode uses the server's 0.04
    penalty: Penalty = CONF
    frozen_time: float = at_least(CONF)
    thaw_time: float = at_least(CONF)
    allowance_poses: tuple[str, ...] = CONF

    def __post_init__(self) -> None:
        coerce_fields(self, "referee")


@dataclass(frozen=True)
class Foul:
    time: float  # s since the episode began
    pair: tuple[str, str]
    depth: float  # m; in simspark mode the normalised penetration depth, for information


def _excluded(a: str, b: str) -> bool:
    """The server's addNotCollideWithColliderName pairs (same side only)."""
    pair = {a[1:] if a[0] in "lr" else a, b[1:] if b[0] in "lr" else b}
    same_side = a[0] == b[0]
    if pair == {"thigh", "torso"}:
        return True
    return same_side and pair in ({"shank", "thigh"}, {"foot", "shank"}, {"toe", "foot"})


def sat_depth(T: np.ndarray, A: np.ndarray, ha: np.ndarray, B: np.ndarray, hb: np.ndarray,
              tolerance: float = 0.0, normalise: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Separating-axis test for P box pairs at once.

    T (P,3) centre difference; A, B (P,3,3) rotations (columns = box axes); ha, hb (P,3)
    half extents. Returns (depth, colliding): with ``normalise`` the depth is the exact
    penetration (negative: separated by that gap along the best axis); without it the
    server's arithmetic decides ``colliding`` and depth is what normalising gives.
    """
    P = len(T)
    axes = np.empty((P, 15, 3))
    a = A.transpose(0, 2, 1)  # rows = box axes
    b = B.transpose(0, 2, 1)
    axes[:, 0:3], axes[:, 3:6] = a, b
    ai, bj = a[:, :, None, :], b[:, None, :, :]  # all 9 edge pairs, crossed by hand (np.cross is slow on small arrays)
    cross = axes[:, 6:15].reshape(P, 3, 3, 3)
    cross[..., 0] = ai[..., 1] * bj[..., 2] - ai[..., 2] * bj[..., 1]
    cross[..., 1] = ai[..., 2] * bj[..., 0] - ai[..., 0] * bj[..., 2]
    cross[..., 2] = ai[..., 0] * bj[..., 1] - ai[..., 1] * bj[..., 0]
    dist = np.abs(axes @ T[:, :, None])[..., 0]  # |T.L| per axis
    ra = (np.abs(axes @ A) @ ha[:, :, None])[..., 0]  # sum_i h_i |a_i . L|
    rb = (np.abs(axes @ B) @ hb[:, :, None])[..., 0]
    norm = np.sqrt((axes * axes).sum(2))
    valid = norm > 1e-9
    overlap = np.where(valid, (ra + rb - dist) / np.where(valid, norm, 1.0), np.inf)
    depth = overlap.min(axis=1)
    if normalise:
        colliding = depth > tolerance
    else:  # server: separated on an axis when |T.L| + tol > rA + rB (degenerate L=0 separates)
        colliding = ~np.any(dist + tolerance > ra + rb, axis=1)
    return depth, colliding


class SelfCollisionReferee:
    """Judges the robot's collider boxes each cycle and keeps the freeze timers."""

    def __init__(self, robot: RobotModel, box_names: tuple[str, ...], settings: RefereeSettings) -> None:
        self.settings = settings
        self.box_names = box_names
        boxes = [robot.body[n] for n in box_names]
        pairs = [(i, k) for i, k in combinations(range(len(boxes)), 2) if not _excluded(box_names[i], box_names[k])]
        self._ia = np.array([p[0] for p in pairs], np.int64)
        self._ib = np.array([p[1] for p in pairs], np.int64)
        half = np.array([np.asarray(b.size) / 2 for b in boxes])
        self._ha, self._hb = half[self._ia], half[self._ib]
        self._half = np.ascontiguousarray(half)
        self._depth = np.empty(len(pairs))
        self._colliding = np.zeros(len(pairs), bool)
        self._excess = -np.inf  # the last judged cycle's largest depth beyond allowance
        self.pair_names = [(box_names[i], box_names[k]) for i, k in pairs]
        # Joints each box freezes: every joint of its limb (the torso lists none).
        limb_joints = {}
        for idx, j in enumerate(robot.joints):
            limb_joints.setdefault(j.limb, []).append(idx)
        self._freeze_of = [np.array(limb_joints.get(b.limb, []) if b.limb != "torso" else [], int) for b in boxes]
        self._n_joints = len(robot.joints)
        self.allowance = np.zeros(len(self.pair_names))
        self.allowance = self._allowances(robot, boxes)
        self.reset()

    def _allowances(self, robot: RobotModel, boxes) -> np.ndarray:
        if self.settings.mode != "penetration":
            return np.zeros(len(self.pair_names))

        worst = np.zeros(len(self.pair_names))
        for pose in self.settings.allowance_poses:
            poses = body_poses(robot, named_joint_angles(robot, pose))
            pos = np.array([poses[b.name][0] for b in boxes])
            rot = np.array([poses[b.name][1] for b in boxes])
            depth, _ = self._judge(pos, rot, all_pairs=True)
            worst = np.maximum(worst, depth)
        return worst

    def reset(self) -> None:
        self.fouls: list[Foul] = []
        self.colliding_cycles = 0
        self.deepest = -np.inf  # m: the episode's deepest penetration beyond the pair's allowance (a foul's margin)
        self._was_colliding = np.zeros(len(self.pair_names), bool)
        self._any_was_colliding = False
        self._last_thaw = -np.inf
        self._none_frozen = np.zeros(self._n_joints, bool)
        self.frozen_until = np.full(self._n_joints, -np.inf)
        self.immune_until = np.full(self._n_joints, -np.inf)

    def _judge(self, pos: np.ndarray, rot: np.ndarray, all_pairs: bool = False):
        """(depth, colliding) per pair. The hot path runs the compiled kernel; ``all_pairs``
        (allowances, tests) runs the vectorised reference ``sat_depth`` on every pair."""
        s = self.settings
        simspark = s.mode == "simspark"
        tol = s.tolerance
        if not all_pairs:
            self._excess = judge_pairs(pos, rot, self._half, self._ia, self._ib, tol, not simspark, self.allowance,
                                       self._depth, self._colliding)
            return self._depth, self._colliding
        T = pos[self._ib] - pos[self._ia]
        depth, hit = sat_depth(T, rot[self._ia], self._ha, rot[self._ib], self._hb,
                               tolerance=tol if simspark else 0.0, normalise=not simspark)
        return depth, hit if simspark else depth > tol + self.allowance

    def judge(self, time: float, pos: np.ndarray, rot: np.ndarray) -> list[Foul]:
        """Check one cycle's box poses; returns the fouls that began now (and freezes joints)."""
        if self.settings.penalty == "off":
            return []
        depth, colliding = self._judge(pos, rot)
        if self._excess > self.deepest:  # the kernel's largest depth beyond allowance this cycle
            self.deepest = self._excess
        if not colliding.any():  # the usual cycle: nothing to record or freeze
            if self._any_was_colliding:
                self._was_colliding[:] = False
                self._any_was_colliding = False
            return []
        self.colliding_cycles += 1
        onset = np.nonzero(colliding & ~self._was_colliding)[0]
        self._was_colliding = colliding.copy()
        self._any_was_colliding = True
        new = [Foul(time, self.pair_names[p], float(depth[p])) for p in onset]
        self.fouls.extend(new)
        if self.settings.penalty == "freeze":
            for p in np.nonzero(colliding)[0]:
                joints = np.concatenate([self._freeze_of[self._ia[p]], self._freeze_of[self._ib[p]]])
                free = joints[(self.immune_until[joints] <= time + 1e-9) & (self.frozen_until[joints] <= time + 1e-9)]
                self.frozen_until[free] = time + self.settings.frozen_time
                self.immune_until[free] = time + self.settings.frozen_time + self.settings.thaw_time
            self._last_thaw = float(self.frozen_until.max())
        return new

    def frozen(self, time: float) -> np.ndarray:
        """Boolean mask (model joint order) of joints held at speed 0 at ``time``."""
        if time + 1e-9 >= self._last_thaw:  # nothing frozen: skip the comparison
            return self._none_frozen
        return self.frozen_until > time + 1e-9


def penetration_depth(robot: RobotModel, q: np.ndarray, a: str, b: str) -> float:
    """Exact penetration depth (m, negative = gap) of two collider boxes for joint angles ``q``."""
    poses = body_poses(robot, q)
    (pa, Ra), (pb_, Rb) = poses[a], poses[b]
    d, _ = sat_depth((pb_ - pa)[None], Ra[None], np.asarray(robot.body[a].size)[None] / 2,
                     Rb[None], np.asarray(robot.body[b].size)[None] / 2)
    return float(d[0])

