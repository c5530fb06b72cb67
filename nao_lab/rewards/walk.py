"""Walk fitness functions, pure functions of a ``WalkTrace`` (ours: the dissertation has no walk;
numbered W.1-W.4 here and in conf/reward/walk_*.yaml).

Notation: d the distance from the start to the target (m); p the progress, d minus the distance
left when the episode ended (m; negative: walked away); T the time to arrive if the robot arrived,
else the episode's time limit (s); e the lateral deviation, the mean distance of the torso from the
start-target line (m); E the effort, the mean over cycles of the joints' mean squared speed
((rad/s)^2). All are maximised.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from nao_lab.settings import CONF, at_least, coerce_fields, defaults_from


@dataclass(frozen=True)
class WalkTrace:
    """What a walk episode leaves for its fitness."""

    progress: float  # p, m toward the target
    time: float  # T, s: to arrival, or the time limit
    arrived: bool
    deviation: float = 0.0  # e, m
    effort: float = 0.0  # E, (rad/s)^2


def walk_speed(t: WalkTrace) -> float:
    """Eq. W.1: f = p / T, the speed toward the target, over the time limit unless the robot
    arrived: arriving sooner pays more, and a fall or a stall pays only the way it came."""
    return t.progress / t.time if t.time > 0 else 0.0


def walk_progress(t: WalkTrace) -> float:
    """Eq. W.2: f = p, the metres gained toward the target (paid per step as each cycle's gain:
    what a policy learns from)."""
    return t.progress


def deviation_cost(t: WalkTrace, weight: float) -> float:
    """Eq. W.3: -w e, the straight path's term."""
    return -weight * t.deviation


def effort_cost(t: WalkTrace, weight: float) -> float:
    """Eq. W.4: -w E, the energy term (joint speeds: the league's motors report no torque)."""
    return -weight * t.effort


class WalkReward(StrEnum):
    walk_speed = "walk_speed"  # eq. W.1, once an episode
    walk_progress = "walk_progress"  # eq. W.2, every cycle's gain


EQUATIONS = {WalkReward.walk_speed: walk_speed, WalkReward.walk_progress: walk_progress}


@dataclass(frozen=True)
@defaults_from("reward/walk_speed")
class WalkRewardSettings:
    """A walk reward and its weights: the ``reward`` group's schema for ``conf/reward/walk_*.yaml``."""

    name: WalkReward = CONF
    deviation_weight: float = at_least(CONF)  # eq. W.3's w, per m of mean deviation (0 = off)
    effort_weight: float = at_least(CONF)  # eq. W.4's w, per (rad/s)^2 (0 = off)
    alive_bonus: float = at_least(CONF)  # a policy's episodes: paid every cycle the robot is up (0 = off)

    def __post_init__(self) -> None:
        coerce_fields(self, "reward")

    @property
    def per_step(self) -> bool:
        """Paid every cycle (W.2's gain), not once for the episode."""
        return self.name == WalkReward.walk_progress

    def score(self, t: WalkTrace) -> float:
        """The episode's reward: its equation plus the weighted terms."""
        return EQUATIONS[self.name](t) + deviation_cost(t, self.deviation_weight) + effort_cost(t, self.effort_weight)
