"""A fifth task, defined here and nowhere in nao_lab: squat as low as the robot can for
``timeout`` seconds without falling (the head's mean height below standing is the score). It is
one module and one conf file (``tests/conf/task/squat.yaml``, whose ``task.module`` names this
module); ``tests/tasks/test_fifth_task.py`` runs it under CMA-ES, PPO, evaluate, replay and
summarise with no other edit of nao-lab."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from typing import ClassVar

import numpy as np

from nao_lab import tasks
from nao_lab.behaviours.slots import SlotBehaviour, SlotPlayer
from nao_lab.envs.nao_env import NaoEnv, Term
from nao_lab.settings import coerce_fields
from nao_lab.stats import wilson_interval
from nao_lab.tasks.kind import Figure, Motion, TaskKind

STANDING = 0.54  # m, the head's height standing


@dataclass(frozen=True)
class SquatSettings:
    name: str = "squat"
    timeout: float = 1.0  # s of squatting
    fall_height: float = 0.30  # m: a head below this has fallen
    foul_penalty: float = 0.5  # fitness lost per foul

    RECORDED: ClassVar[tuple[str, ...]] = ()
    start_pose = "standing_zero"
    ball = False
    targeted = False
    behaviour_pose = None
    draws = False

    def __post_init__(self) -> None:
        coerce_fields(self, "task")

    def noiseless(self) -> "SquatSettings":
        return self


class SquatReward(StrEnum):
    squat_depth = "squat_depth"


@dataclass(frozen=True)
class SquatRewardSettings:
    name: SquatReward = SquatReward.squat_depth

    def __post_init__(self) -> None:
        coerce_fields(self, "reward")


@dataclass(frozen=True)
class SquatOutcome:
    fitness: float
    reward: float
    depth: float  # m, the head's mean height below standing
    fell: bool
    fouls: int
    cycles: int
    sim_failed: bool

    @property
    def success(self) -> bool:
        return not self.fell and self.fouls == 0

    @property
    def score(self) -> float:
        return self.depth


class SquatEpisode:
    """Squat: the head's mean height below standing is the reward, once at the end; a fall ends
    the episode (reward -1); fouls cost ``foul_penalty`` each."""

    def __init__(self, settings: SquatSettings, reward: SquatRewardSettings | None = None) -> None:
        self.settings, self.reward_settings = settings, reward or SquatRewardSettings()
        self.observation_terms = [Term("head_height", [0.0], [1.0], lambda p: np.array([p.head_pos[2]]))]
        self.outcome: SquatOutcome | None = None

    def on_reset(self, env: NaoEnv, p) -> None:
        self.env, self._k, self._heights, self._done, self.outcome = env, 0, [], False, None
        self._limit = round(self.settings.timeout / env.sim.cycle)
        self._slots = env.reset_options.get("motion") is not None  # a slot behaviour's episode ends itself

    def reward(self, p, truncating: bool = False):
        self._k += 1
        h = float(p.head_pos[2])
        self._heights.append(h)
        fell = h < self.settings.fall_height
        self._done = bool(p.sim_failed) or fell or (self._slots and self._k >= self._limit)
        if not (self._done or truncating):
            return 0.0, {}
        depth = STANDING - float(np.mean(self._heights))
        reward = -1.0 if fell else depth / STANDING
        fitness = reward - self.settings.foul_penalty * self.env.fouls
        if p.sim_failed or not math.isfinite(fitness):
            fitness = reward = math.nan
        self.outcome = SquatOutcome(fitness, reward, depth, fell, self.env.fouls, self._k, bool(p.sim_failed))
        terms = {"squat_depth": reward}
        if self.env.fouls:
            terms["fouls"] = -self.settings.foul_penalty * self.env.fouls
        return (0.0, {}) if p.sim_failed else (float(sum(terms.values())), terms)

    def terminated(self, p) -> bool:
        return self._done


class SquatTask:
    """Plays a slot behaviour through the squat's episode, then holds its last targets."""

    def __init__(self, env: NaoEnv) -> None:
        self.env = env

    def run(self, behaviour: SlotBehaviour, seed: int) -> SquatOutcome:
        env = self.env
        env.reset(seed=seed, options={"motion": Motion(behaviour.cycles(env.sim.cycle), behaviour.duration)})
        player = SlotPlayer(behaviour, env.robot, env.sim.cycle)
        player.start(np.radians(env.sim.last.q))
        while True:
            if any(env.drive(np.degrees(player.targets()))):
                return env.task.outcome


def summarise(outs: list[SquatOutcome]) -> dict:
    n, ok = len(outs), [o for o in outs if o.success]
    return {"trials": n, "success_rate": len(ok) / n if n else 0.0, "success_ci95": list(wilson_interval(len(ok), n)),
            "depth_mean": float(np.mean([o.depth for o in outs])) if n else None,
            "fouls_mean": float(np.mean([o.fouls for o in outs])) if n else 0.0}


def describe(f: dict) -> str:
    return f"squat: {100 * f['success_rate']:.1f}% of {f['trials']} trials stayed up, mean depth {f['depth_mean']:.3f} m"


def check(settings, reward, robot, neural: bool = False) -> None:
    if reward is not None and not isinstance(reward, SquatRewardSettings):
        raise ValueError(f"reward={reward.name} is not a squat reward")


KIND = tasks.register(TaskKind(
    name="squat", title="squat", settings=SquatSettings, reward=SquatRewardSettings, headline="depth_mean",
    table=(Figure("depth_mean", "depth (m)", 1.0, "{:.3f}"),), score_label="depth (m)", slot_task=SquatTask,
    env_task=SquatEpisode, check=check, failed=lambda: SquatOutcome(math.nan, math.nan, math.nan, False, 0, 0, True),
    summarise=summarise, describe=describe, plot=lambda out, outcomes, title: None))
