"""The walk task: from standing, walk to a target ``distance`` metres away in ``direction``.

An episode: the robot starts in ``start_pose`` (FC Portugal's bent-knee stance); the target lies
``distance`` m from its torso, ``direction`` degrees left of its heading (``direction_noise``: a
bearing drawn per trial). It ends once the torso is within ``arrive_radius`` of the target
(arrived), once the torso drops below ``fall_height`` (fell: the server's not-standing rule), or
at ``timeout``. A gait (``behaviour=gait``, ``WalkTask``) is told the target's bearing in its
torso frame each cycle, as a team's localisation tells its walk engine; a policy observes it.

The outcome is a plain record: arrived, fell, the time, the progress toward the target, the
speed (progress over time), the mean deviation from the start-target line, the final heading's
error (``heading``: a final heading asked for), the effort (joint speeds) and the fouls. The
fitness is the reward of its trace (``nao_lab.rewards.walk``) minus a fall's and the fouls'
penalties; success is arriving without a fall (and, with ``heading``, facing it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import ClassVar, Optional

import numpy as np

from nao_lab.behaviours.gait import GaitBehaviour, GaitPlayer
from nao_lab.envs.nao_env import NaoEnv, Term
from nao_lab.plots import pyplot, save
from nao_lab.rewards.walk import WalkReward, WalkRewardSettings, WalkTrace
from nao_lab.settings import CONF, at_least, choices, coerce_fields, defaults_from, within
from nao_lab.sim.poses import StartPoseName, check_start
from nao_lab.stats import wilson_interval
from nao_lab.tasks.kick import yaw_of
from nao_lab.tasks.kind import Figure, TaskKind

STANDING_STARTS = ("standing_bent_knees", "standing_zero")


def wrap(angle: float) -> float:
    """An angle (rad) in [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True)
@defaults_from("task/walk")
class WalkSettings:
    """Knobs of the walk task: the ``task`` group's schema for ``task=walk``, defaults from
    ``conf/task/walk.yaml`` (which documents each)."""

    name: str = CONF
    distance: float = within(CONF, 0.1, 100.0)  # m to the target
    direction: float = within(CONF, -180.0, 180.0)  # deg, the target's bearing from the start heading, left +
    direction_noise: float = within(CONF, 0.0, 180.0)  # deg, std of the bearing drawn per trial
    heading: Optional[float] = CONF  # deg, the heading to arrive facing, from the start's (None: any)
    heading_tolerance: float = within(CONF, 0.0, 180.0)  # deg of the arrival heading's error that still succeeds
    arrive_radius: float = within(CONF, 0.01, 10.0)  # m of the torso from the target that is arriving
    timeout: float = within(CONF, 0.0, 600.0, open_lo=True)  # s
    start_pose: StartPoseName = CONF
    fall_height: float = at_least(CONF)  # m, torso centre height below which the robot has fallen
    fall_penalty: float = at_least(CONF)  # fitness lost when the robot falls
    foul_penalty: float = at_least(CONF)  # fitness lost per self-collision foul
    clock_period: float = within(CONF, 0.0, 10.0)  # s: a policy's observation carries a clock of this period (0 = none)

    # what a gait file records of the episode it was made for (nao_lab.behaviours.xml_io)
    RECORDED: ClassVar[tuple[str, ...]] = ("start_pose",)

    def __post_init__(self) -> None:
        coerce_fields(self, "task")
        if self.name != "walk":
            raise ValueError(f"task.name={self.name!r}: these are the walk's settings")
        if str(self.start_pose) not in STANDING_STARTS:
            raise ValueError(f"task.start_pose={self.start_pose}: a walk starts standing: choose one of "
                             f"{', '.join(STANDING_STARTS)}")
        if self.heading is not None and not -180 <= self.heading <= 180:
            raise ValueError(f"task.heading={self.heading} must be within [-180, 180] deg (null: any)")
        if self.arrive_radius >= self.distance:
            raise ValueError(f"task.arrive_radius={self.arrive_radius} must be below task.distance={self.distance}")

    # what the rest of nao-lab asks of any task's settings (nao_lab.tasks)
    targeted = False  # no target per trial from an evaluation's grid
    behaviour_pose = None  # a gait starts from the stance it finds

    @property
    def ball(self) -> bool:
        return False

    @property
    def draws(self) -> bool:
        """Does the task draw anything per trial (beside the server's noise)? The target's bearing."""
        return self.direction_noise > 0

    def noiseless(self) -> "WalkSettings":
        return replace(self, direction_noise=0.0)


@dataclass(frozen=True)
class WalkOutcome:
    """One walk episode's result: plain numbers, what evaluators hand back."""

    fitness: float
    reward: float
    arrived: bool
    fell: bool
    time: float  # s: to arrival, else the episode's length
    progress: float  # m toward the target
    deviation: float  # m, mean distance from the start-target line
    heading_error: float  # deg, the arrival heading's error (0 without task.heading)
    fouls: int
    effort: float  # (rad/s)^2, mean squared joint speed
    cycles: int
    sim_failed: bool
    on_heading: bool = True  # arrived facing task.heading (always, without one)

    @property
    def success(self) -> bool:
        return self.arrived and not self.fell and self.on_heading and not self.sim_failed

    @property
    def speed(self) -> float:
        """m/s toward the target over the episode (to arrival, or to its end)."""
        return self.progress / self.time if self.time > 0 else 0.0

    @property
    def score(self) -> float:
        """The speed (m/s) of a trial that arrived (NaN otherwise): a learning curve's score."""
        return self.speed if self.success else math.nan


def summarise(outs: list[WalkOutcome]) -> dict:
    """The walk's figures over trials: success (95% Wilson interval), speed over the successful
    trials and over all, falls, deviation, fouls."""
    n = len(outs)
    ran = [o for o in outs if not o.sim_failed]
    wins = [o for o in outs if o.success]
    mean = lambda xs: float(np.mean(xs)) if xs else None  # noqa: E731
    return {
        "trials": n,
        "success_rate": len(wins) / n if n else 0.0,
        "success_ci95": list(wilson_interval(len(wins), n)),
        "speed_mean": mean([o.speed for o in wins]),  # m/s, the trials that arrived
        "speed_min": float(min(o.speed for o in wins)) if wins else None,
        "speed_all_mean": mean([o.speed for o in ran]),  # m/s toward the target, every trial
        "time_mean": mean([o.time for o in wins]),
        "progress_mean": mean([o.progress for o in ran]),
        "fall_rate": mean([float(o.fell) for o in ran]),
        "deviation_mean": mean([o.deviation for o in ran]),
        "heading_error_mean": mean([o.heading_error for o in wins]),
        "fouls_mean": float(np.mean([o.fouls for o in outs])) if n else 0.0,
        "sim_failed": n - len(ran),
    }


def describe(f: dict) -> str:
    lo, hi = f["success_ci95"]
    speed = f"{f['speed_mean']:.3f} m/s (slowest {f['speed_min']:.3f})" if f["speed_mean"] is not None else "-"
    return (f"success {100 * f['success_rate']:.1f}% (95% CI {100 * lo:.1f}-{100 * hi:.1f}%) over {f['trials']} trials, "
            f"speed {speed} in those, {f['speed_all_mean'] or 0:.3f} m/s over all, falls "
            f"{100 * (f['fall_rate'] or 0):.1f}%, mean deviation {f['deviation_mean'] or 0:.3f} m, "
            f"fouls {f['fouls_mean']:.3f} per trial")


def score(trace: WalkTrace, fell: bool, fouls: int, s: WalkSettings, r: WalkRewardSettings) -> tuple[float, float]:
    """(fitness, reward): the reward minus the fall's and the fouls' penalties. Maximised."""
    reward = r.score(trace)
    fitness = reward
    for term in penalties(fell, fouls, s).values():
        fitness += term
    return fitness, reward


def penalties(fell: bool, fouls: int, s: WalkSettings) -> dict[str, float]:
    return {"fouls": -(s.foul_penalty * fouls), "fall": -(s.fall_penalty * float(fell))}


def check_reward(r) -> WalkRewardSettings:
    if not isinstance(r, WalkRewardSettings):
        raise ValueError(f"reward={r.name} is not a walk reward: choose one of {choices(WalkReward)}")
    return r


class WalkEpisode:
    """The walk's episode, as a ``NaoEnv`` task: the one definition a gait's trials (``WalkTask``),
    a policy's (``PolicyRunner``, the PPO path) and the Gymnasium id play.

    Observation terms (after the base environment's): the torso's height (m), the world's up axis
    in the torso frame, the target's distance (m) and bearing (its sine and cosine) in the torso
    frame, and with ``clock_period`` a clock (sine and cosine of the time over it). Reward: with
    ``walk_progress`` (W.2) each cycle's gain toward the target and ``alive_bonus``; with
    ``walk_speed`` (W.1) the score once, on the last step; the fouls as they happen, and at the end
    the fall and the W.3 / W.4 terms. So the return of a sparse reward is the outcome's fitness,
    and a per-step one's sums to it (with ``alive_bonus`` 0)."""

    def __init__(self, settings: WalkSettings, reward: WalkRewardSettings | None = None) -> None:
        self.settings = settings
        self.reward_settings = check_reward(reward or WalkRewardSettings())
        self.observation_terms = [
            Term("torso_height", [0.0], [2.0], lambda p: np.array([p.torso_pos[2]])),
            Term("up", [-1.0] * 3, [1.0] * 3, lambda p: np.asarray(p.torso_rot[2, :], float)),
            Term("target", [0.0, -1.0, -1.0], [200.0, 1.0, 1.0], self._target_term),
        ]
        if settings.clock_period > 0:
            w = 2 * math.pi / settings.clock_period
            self.observation_terms.append(Term("clock", [-1.0] * 2, [1.0] * 2,
                                               lambda p: np.array([math.sin(w * p.time), math.cos(w * p.time)])))
        self.env: NaoEnv | None = None
        self.target = np.zeros(2)
        self.outcome: WalkOutcome | None = None

    # -- where the target is ------------------------------------------------------------
    def bearing(self, p) -> float:
        """rad: the target's bearing in the torso frame, left positive (the gait's command)."""
        d = self.target - p.torso_pos[:2]
        return wrap(math.atan2(d[1], d[0]) - yaw_of(p.torso_rot))

    def _target_term(self, p) -> np.ndarray:
        b = self.bearing(p)
        return np.array([float(np.linalg.norm(self.target - p.torso_pos[:2])), math.sin(b), math.cos(b)])

    # -- the episode ----------------------------------------------------------------------
    def on_reset(self, env: NaoEnv, p) -> None:
        s = self.settings
        self.env = env
        self.origin = np.asarray(p.torso_pos[:2], float).copy()
        self.yaw0 = yaw_of(p.torso_rot)
        bearing = math.radians(s.direction)
        if s.direction_noise > 0:
            bearing += math.radians(s.direction_noise) * float(env.np_random.normal())
        self.line = np.array([math.cos(self.yaw0 + bearing), math.sin(self.yaw0 + bearing)])
        self.target = self.origin + s.distance * self.line
        # a slot-free driver's episode ends itself at the timeout; a policy's is truncated there
        self._ends_itself = env.max_cycles is None
        self._limit = env.max_cycles or max(1, round(s.timeout / env.sim.cycle))
        self._k = 0
        self._progress = 0.0
        self._deviation = self._effort = 0.0
        self._fell = self._arrived = self._done = False
        self._time = 0.0
        self.outcome = None

    def _measure(self, p) -> float:
        """This cycle's progress toward the target (m), with the deviation and effort added up."""
        rel = np.asarray(p.torso_pos[:2], float) - self.origin
        self._deviation += abs(self.line[0] * rel[1] - self.line[1] * rel[0])
        qd = np.radians(np.asarray(p.qd, float))
        self._effort += float(qd @ qd) / len(qd)
        return self.settings.distance - float(np.linalg.norm(self.target - p.torso_pos[:2]))

    def reward(self, p, truncating: bool = False) -> tuple[float, dict[str, float]]:
        s, r = self.settings, self.reward_settings
        self._k += 1
        failed = bool(p.sim_failed)
        terms: dict[str, float] = {}
        if not failed:
            progress = self._measure(p)
            if r.per_step:
                terms[r.name.value] = progress - self._progress
            self._progress = progress
            self._fell = float(p.torso_pos[2]) < s.fall_height
            self._arrived = not self._fell and s.distance - progress <= s.arrive_radius
            if r.alive_bonus > 0 and not self._fell:
                terms["alive"] = r.alive_bonus
        if p.fouls:
            terms["fouls"] = -s.foul_penalty * len(p.fouls)
        self._done = failed or self._fell or self._arrived or (self._ends_itself and self._k >= self._limit)
        if self._done or truncating:
            self.outcome = self._finish(failed, p)
            if not r.per_step:
                terms[r.name.value] = self.outcome.reward
            else:
                extra = self.outcome.reward - self._progress  # W.3 / W.4 of the whole episode
                if extra:
                    terms["shaping"] = extra
            if self._fell:
                terms["fall"] = -s.fall_penalty
        return float(sum(terms.values())), terms

    def _finish(self, failed: bool, p) -> WalkOutcome:
        s, env = self.settings, self.env
        cycle = env.sim.cycle
        time = self._k * cycle
        heading_error = 0.0
        if s.heading is not None and not failed:
            heading_error = abs(math.degrees(wrap(yaw_of(p.torso_rot) - self.yaw0 - math.radians(s.heading))))
        trace = WalkTrace(self._progress, time if self._arrived else s.timeout, self._arrived,
                          self._deviation / max(1, self._k), self._effort / max(1, self._k))
        fitness, reward = score(trace, self._fell, env.fouls, s, self.reward_settings)
        if failed or not math.isfinite(fitness):
            fitness = reward = math.nan
        return WalkOutcome(fitness, reward, self._arrived, self._fell, time, self._progress, trace.deviation,
                           heading_error, env.fouls, trace.effort, self._k, failed,
                           on_heading=s.heading is None or heading_error <= s.heading_tolerance)

    def terminated(self, p) -> bool:
        return self._done


class WalkTask:
    """Plays gaits (``behaviour=gait``) through the walk's episode in one environment, every joint
    driven (``tasks.slot_env``): each cycle the gait's targets for the target's bearing. The
    episode judges and scores; this only chooses each cycle's targets."""

    def __init__(self, env: NaoEnv) -> None:
        if env.action_mode != "targets_all" or not isinstance(env.task, WalkEpisode):
            raise ValueError("a gait drives every joint through the walk's episode: build its NaoEnv with "
                             "nao_lab.tasks.slot_env")
        self.env = env
        self._player: GaitPlayer | None = None

    def run(self, behaviour: GaitBehaviour, seed: int, target=None) -> WalkOutcome:
        if not isinstance(behaviour, GaitBehaviour):
            raise ValueError("task=walk plays a gait (behaviour=gait) or a policy (behaviour=neural), not slots")
        if target is not None:
            raise ValueError("a target from a grid is for task=targeted_kick; the walk's is task.distance and task.direction")
        env = self.env
        env.reset(seed=seed)
        episode, sim = env.task, env.sim
        if self._player is None or self._player.gait is not behaviour:
            self._player = GaitPlayer(behaviour, env.robot, sim.cycle)
        player = self._player
        player.start(sim.last.q)
        recording = env.recording
        while True:
            p = sim.last
            if recording:
                env.annotate(slot=player.steps)
            if any(env.drive(player.targets(p.gyro, episode.bearing(p)))):
                return episode.outcome


def plot_distribution(out: Path, outcomes: list[WalkOutcome], title: str) -> Path | None:
    """An evaluation's distribution: the speed of the trials that arrived, and each trial's
    progress against its deviation (falls in red)."""
    ran = [o for o in outcomes if not o.sim_failed]
    if not ran:
        return None
    plt = pyplot()
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    speeds = [o.speed for o in ran if o.success]
    if speeds:
        a.hist(speeds, bins=min(40, max(5, len(speeds) // 10)), color="tab:green")
    a.set_xlabel("speed toward the target (m/s), trials that arrived")
    a.set_ylabel("trials")
    fell = np.array([o.fell for o in ran], bool)
    prog = np.array([o.progress for o in ran])
    dev = np.array([o.deviation for o in ran])
    b.scatter(prog[~fell], dev[~fell], s=6, label="up")
    b.scatter(prog[fell], dev[fell], s=6, color="tab:red", label="fell")
    b.set_xlabel("progress toward the target (m)")
    b.set_ylabel("mean deviation from the line (m)")
    b.legend(fontsize=8)
    rate = 100 * len(speeds) / len(outcomes)
    fig.suptitle(f"{title}: {rate:.1f}% of {len(outcomes)} trials arrived"
                 + (f", mean {np.mean(speeds):.3f} m/s" if speeds else ""), fontsize=10)
    return save(fig, Path(out))


def check(settings: WalkSettings, reward, robot, neural: bool = False) -> None:
    if reward is not None:
        check_reward(reward)
    check_start(robot, str(settings.start_pose), "task.start_pose")


def failed() -> WalkOutcome:
    nan = math.nan
    return WalkOutcome(nan, nan, False, False, nan, nan, nan, nan, 0, nan, 0, True)


TASK = TaskKind(
    name="walk", title="walk", settings=WalkSettings, reward=WalkRewardSettings, headline="success_rate",
    table=(Figure("success_rate", "success (%)", 100.0, "{:.1f}"),
           Figure("speed_mean", "speed (m/s)", 1.0, "{:.3f}"),
           Figure("fall_rate", "falls (%)", 100.0, "{:.1f}", higher_is_better=False)),
    score_label="speed (m/s)", slot_task=WalkTask, env_task=WalkEpisode, check=check, failed=failed,
    summarise=summarise, describe=describe, plot=plot_distribution, plays=("gait", "neural"))
