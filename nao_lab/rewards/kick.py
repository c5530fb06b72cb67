"""Kick and targeted-kick fitness functions (dissertation chapters 6 and 7), pure functions
of a ``KickTrace``.

Notation (``shared/reference/dissertation.md``): dx, dy the ball's displacement along and
across the robot's initial facing direction (m, y to the left); s_b the 1-based index of the
slot active when the ball first touched a foot (0: never; S + 1: only after the behaviour);
S the number of slots. The kick rewards are maximised; ``target_distance`` is a distance and
is minimised (see its docstring for how the optimisers are told).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from nao_lab.rewards.margins import NO_BOXES_MET
from nao_lab.settings import CONF, at_least, coerce_fields, defaults_from


@dataclass(frozen=True)
class KickTrace:
    """What a kick episode leaves for its fitness."""

    dx: float  # m, ball displacement along the robot's initial heading
    dy: float  # m, across it (left positive)
    touch_slot: int  # s_b: 1-based slot active at the first foot-ball contact; 0 never; slots + 1 after the behaviour
    slots: int  # S
    ball_final: tuple[float, float] = (0.0, 0.0)  # m, final ball position relative to the robot's start, its frame
    target: tuple[float, float] | None = None  # m, the targeted kick's target in the same frame
    fell: bool = False
    fouls: int = 0
    deepest: float = NO_BOXES_MET  # m: the deepest self-penetration beyond the pair's resting overlap (negative: a gap)
    sway: float = 0.0  # rad: the torso's largest tilt from vertical from the kick's start to the end of the fall watch
    turn: float = 0.0  # rad: the torso's largest turn from its start heading while within 60 deg of upright


def kick_distance(t: KickTrace) -> float:
    """Eq. 6.2: f = dx^2 - dy^2, far and straight (the dissertation's first, ungated try)."""
    return t.dx * t.dx - t.dy * t.dy


def kick_slot_gated(t: KickTrace) -> float:
    """Eq. 6.3: f = s_b / S while the ball was first touched before the last slot (s_b < S),
    else 1 + (dx^2 - dy^2) / 256: the swing must come first, then distance counts
    (256 = 16 m straight, so f > 2 is beyond 16 m)."""
    if t.touch_slot < t.slots:
        return t.touch_slot / t.slots
    return 1.0 + kick_distance(t) / 256.0


def kick_gated_linear(t: KickTrace, weight: float) -> float:
    """Eq. 6.3 plus ``weight`` per metre of dx - |dy| once the gate is passed (ours): eq. 6.3
    pays 2 dx / 256 per metre, 0.023 at 3 m, so a search buys safety (a fall costs 0.5) with
    distance; a linear term keeps a metre's worth at short range."""
    f = kick_slot_gated(t)
    return f if t.touch_slot < t.slots else f + weight * (t.dx - abs(t.dy))


def kick_sparse(t: KickTrace) -> float:
    """Eq. 6.4: f = (dx^2 - dy^2) / 256 at the episode's end (the neural behaviours' sparse reward)."""
    return kick_distance(t) / 256.0


def target_distance(t: KickTrace) -> float:
    """Eq. 7.2: f = sqrt(dx^2 + dy^2) with dx, dy between the target and the final ball position (m).

    A distance, so smaller is better. Every optimiser in nao-lab maximises fitness, so the
    kick task's fitness is the negative of this (``SENSE["target_distance"] = -1``) and the
    penalties are subtracted from that; records keep the distance itself as ``reward``.
    """
    if t.target is None:
        raise ValueError("target_distance needs a target: use it with task=targeted_kick")
    return math.hypot(t.ball_final[0] - t.target[0], t.ball_final[1] - t.target[1])


REWARDS = {
    "kick_distance": kick_distance,
    "kick_slot_gated": kick_slot_gated,
    "kick_gated_linear": kick_gated_linear,
    "kick_sparse": kick_sparse,
    "target_distance": target_distance,
}
SENSE = {"kick_distance": 1.0, "kick_slot_gated": 1.0, "kick_gated_linear": 1.0, "kick_sparse": 1.0, "target_distance": -1.0}


class KickReward(StrEnum):
    kick_distance = "kick_distance"  # eq. 6.2
    kick_slot_gated = "kick_slot_gated"  # eq. 6.3
    kick_gated_linear = "kick_gated_linear"  # eq. 6.3 + a linear distance term (ours)
    kick_sparse = "kick_sparse"  # eq. 6.4
    target_distance = "target_distance"  # eq. 7.2 (minimised)


@dataclass(frozen=True)
@defaults_from("reward/kick_slot_gated")
class KickRewardSettings:
    """A kick reward: the ``reward`` group's schema for the kick rewards (``conf/reward/kick_*.yaml``,
    ``target_distance.yaml``)."""

    name: KickReward = CONF
    approach_weight: float = at_least(0.0)  # a policy's episodes: per-step weight of the kicking foot's approach to the ball (m; ours, 0 = off)
    progress_weight: float = at_least(0.0)  # a policy's episodes: per-step weight of the ball's progress toward the target or forward (m; ours, 0 = off)
    linear_weight: float = at_least(0.1)  # kick_gated_linear: fitness per metre of dx - |dy| beyond eq. 6.3's

    def __post_init__(self) -> None:
        coerce_fields(self, "reward")

    def score(self, trace: KickTrace) -> float:
        if self.name == KickReward.kick_gated_linear:
            return kick_gated_linear(trace, self.linear_weight)
        return REWARDS[self.name](trace)

    @property
    def gated(self) -> bool:
        """Does it read s_b, the slot of the first foot-ball contact (eq. 6.3 and its linear
        variant)? A world that reports no contacts (the league's server) cannot score it."""
        return self.name in (KickReward.kick_slot_gated, KickReward.kick_gated_linear)

    @property
    def sense(self) -> float:
        """+1: maximised; -1: a distance, minimised (the fitness is its negative)."""
        return SENSE[self.name]
