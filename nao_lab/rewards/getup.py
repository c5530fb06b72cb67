"""Get-up fitness functions (dissertation chapter 5), pure functions of a ``GetUpTrace``.

Notation (``shared/reference/dissertation.md``): h_f the final head height; dt the time from
lying on the ground until standing if the robot stood, else the duration of the motion; h_i
the head height at cycle i = 0..n of the motion; ``standing`` the standing head height (0.54 m).
All are maximised. A robot counts as standing when its head is within ``tolerance`` of
``standing`` (the zero pose rests 1 mm low on its contacts).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from nao_lab.rewards.margins import NO_BOXES_MET
from nao_lab.settings import CONF, at_least, coerce_fields, defaults_from, within


@dataclass(frozen=True)
class GetUpTrace:
    """What a get-up episode leaves for its fitness."""

    heights: tuple[float, ...]  # head height per cycle of the motion, m (i = 0..n)
    final_height: float  # h_f, m
    stood: bool  # stood stably before the episode ended
    dt: float  # s: time until standing if stood, else the motion's duration
    fouls: int = 0
    airborne: float = 0.0  # s with no body part on the ground
    deepest: float = NO_BOXES_MET  # m: the deepest self-penetration beyond the pair's resting overlap (negative: a gap)
    sway: float = 0.0  # rad: the torso's largest tilt from vertical while it was held standing


def _stands(t: GetUpTrace, standing: float, tolerance: float) -> bool:
    return t.stood and t.final_height >= standing - tolerance


def getup_final_height(t: GetUpTrace, standing: float = 0.54) -> float:
    """Eq. 5.4: f = min(0.54, h_f) / 0.54, the final head height as a share of standing."""
    return min(standing, t.final_height) / standing


def getup_time(t: GetUpTrace, standing: float = 0.54, tolerance: float = 0.02) -> float:
    """Eq. 5.5: f = h_f / 0.54 while not standing; f = 1 + 3 / dt once standing (faster is higher)."""
    if not _stands(t, standing, tolerance):
        return min(standing, t.final_height) / standing
    return 1.0 + 3.0 / t.dt


def getup_time_capped(t: GetUpTrace, standing: float = 0.54, tolerance: float = 0.02, limit: float = 10.0) -> float:
    """Eq. 5.6: f = 10 / dt if dt > 10 s; 1 + h_f / 0.54 if not standing within 10 s;
    2 + 3 / dt if standing within 10 s. f < 1: longer than 10 s; 1..2: did not stand; > 2: stood."""
    if t.dt > limit:
        return limit / t.dt
    if not _stands(t, standing, tolerance):
        return 1.0 + min(standing, t.final_height) / standing
    return 2.0 + 3.0 / t.dt


def getup_discounted(t: GetUpTrace, standing: float = 0.54, tolerance: float = 0.02, limit: float = 10.0,
                     gamma: float = 0.98) -> float:
    """Eq. 5.7 (the dissertation's choice): as eq. 5.6, but a robot that did not stand scores
    1 + sum_i g^(n-i) h_i / sum_i g^(n-i) 0.54, a discounted mean of its head heights that
    weighs the last cycles most (g = ``gamma``, 0.98)."""
    if t.dt > limit:
        return limit / t.dt
    if not _stands(t, standing, tolerance):
        h = np.minimum(np.asarray(t.heights, float), standing)
        w = gamma ** np.arange(len(h) - 1, -1, -1)  # g^(n-i), i = 0..n
        return 1.0 + float(w @ h) / float(w.sum() * standing)
    return 2.0 + 3.0 / t.dt


# -- per-step rewards (the neural path: a reward every cycle) ------------------------------------
# h_t is the head height as a share of standing, min(0.54, h) / 0.54, so "h_t = 1" (standing) means
# the head within the task's stand tolerance of 0.54 m and held there as the slot episode judges a
# stand (``standing`` below): the zero pose rests 1 mm low on its contacts, and a head that merely
# touches 0.54 m in a jump is not a stand.


def getup_height(h: float, standing_height: float = 0.54) -> float:
    """Eq. 5.8: f_t = min(0.54, h_t) / 0.54, the head height this cycle as a share of standing
    (the dissertation's policy learned to sit with it)."""
    return min(standing_height, h) / standing_height


def getup_progress(h: float, h_best: float, standing: bool, standing_height: float = 0.54) -> float:
    """Eq. 5.9: f_t = 2 while standing; else +1 for a head higher than the best so far (h_best, m),
    -1 otherwise (not higher: equal counts as no progress)."""
    if standing:
        return 2.0
    return 1.0 if getup_height(h, standing_height) > getup_height(h_best, standing_height) else -1.0


def getup_progress_delta(h: float, h_best: float, standing: bool, standing_height: float = 0.54) -> float:
    """Eq. 5.10: eq. 5.9 with the change d = |h_t - h_best| (shares of standing) added to its size:
    2 while standing, 1 + d for a new best, -1 - d otherwise."""
    if standing:
        return 2.0
    now, best = getup_height(h, standing_height), getup_height(h_best, standing_height)
    d = abs(now - best)
    return 1.0 + d if now > best else -1.0 - d


def upright(cos_tilt: float) -> float:
    """Shaping of ours (not the dissertation's): the torso's uprightness this cycle, the cosine of
    its axis' tilt from vertical (1 upright, 0 lying, -1 upside down)."""
    return float(cos_tilt)


def joint_speed_cost(qd_deg: np.ndarray) -> float:
    """Shaping of ours: the joints' mean squared speed this cycle, in (rad/s)^2 (a calm motion
    costs little, the league's top speed of about 7 rad/s about 49)."""
    qd = np.radians(np.asarray(qd_deg, float))
    return float(qd @ qd) / len(qd)


class GetUpReward(StrEnum):
    getup_final_height = "getup_final_height"  # eq. 5.4
    getup_time = "getup_time"  # eq. 5.5
    getup_time_capped = "getup_time_capped"  # eq. 5.6
    getup_discounted = "getup_discounted"  # eq. 5.7
    getup_height = "getup_height"  # eq. 5.8, per step
    getup_progress = "getup_progress"  # eq. 5.9, per step
    getup_progress_delta = "getup_progress_delta"  # eq. 5.10, per step


STEP_REWARDS = {"getup_height": getup_height, "getup_progress": getup_progress,
                "getup_progress_delta": getup_progress_delta}
PER_STEP = tuple(STEP_REWARDS)


@dataclass(frozen=True)
@defaults_from("reward/getup_discounted")
class GetUpRewardSettings:
    """A get-up reward and its parameters: the ``reward`` group's schema for the get-up
    rewards (``conf/reward/getup_*.yaml``)."""

    name: GetUpReward = CONF
    gamma: float = within(CONF, 0.0, 1.0, open_lo=True)  # eq. 5.7's discount (getup_discounted only)
    upright_weight: float = at_least(CONF)  # a policy's episodes: weight of the per-step upright term (ours; 0 = off)
    joint_speed_weight: float = at_least(CONF)  # a policy's episodes: weight of the per-step joint-speed cost (ours; 0 = off)
    stand_to_timeout: bool = False  # per-step rewards: the stand that ends an episode pays standing's reward to the timeout

    def __post_init__(self) -> None:
        coerce_fields(self, "reward")

    @property
    def per_step(self) -> bool:
        """Paid every cycle (eq. 5.8-5.10), not once for the episode."""
        return self.name in STEP_REWARDS

    def step(self, h: float, h_best: float, standing: bool, standing_height: float) -> float:
        """This cycle's per-step reward: head height ``h``, the best before it ``h_best`` (m)."""
        if self.name == GetUpReward.getup_height:
            return getup_height(h, standing_height)
        return STEP_REWARDS[self.name](h, h_best, standing, standing_height)

    def rest_of_stand(self, cycles_left: int, standing_height: float) -> float:
        """``stand_to_timeout`` (ours): what the cycles left to the timeout would have paid standing,
        paid on the cycle a stable stand ends the episode. Without it a per-step reward makes standing
        a loss: the stand ends the episode, and with it every later cycle's reward (eq. 5.8 pays
        sitting on at about 0.5 a cycle; the dissertation's policy sat)."""
        if not self.per_step:
            raise ValueError(f"reward={self.name} is paid once: stand_to_timeout is for the per-step rewards")
        return self.step(standing_height, standing_height, True, standing_height) * max(0, cycles_left)

    def score(self, trace: GetUpTrace, standing: float, tolerance: float, limit: float) -> float:
        """The reward of ``trace``, each parameter passed to the equation that takes it."""
        if self.per_step:
            raise ValueError(f"reward={self.name} is paid per step: it has no episode score")
        if self.name == GetUpReward.getup_final_height:
            return getup_final_height(trace, standing=standing)
        if self.name == GetUpReward.getup_time:
            return getup_time(trace, standing=standing, tolerance=tolerance)
        if self.name == GetUpReward.getup_time_capped:
            return getup_time_capped(trace, standing=standing, tolerance=tolerance, limit=limit)
        return getup_discounted(trace, standing=standing, tolerance=tolerance, limit=limit, gamma=self.gamma)
