"""The get-up task: lying after a fall, play a slot behaviour, stand up (dissertation chapter 5).

An episode: the robot starts lying after a real fall from standing (``fall="back"`` or
``"front"``; ``start="placed"`` puts it down lying instead), plays the candidate behaviour
through the league actuation, then moves to ``after_pose`` and holds it (the zero pose; FC
Portugal judges its own get-ups with its Zero_Bent_Knees), each limb's joints arriving
together (``after_move``, ``nao_lab.behaviours.slots.PoseMove``). It ends once the robot stands
stably (head within ``stand_tolerance`` of ``standing_height`` for ``stand_hold`` seconds), at
``timeout`` seconds after the behaviour began, or early once the behaviour is over and the
robot lies still.
The head height is recorded every cycle (50 Hz). The outcome is a plain record; the fitness is
``reward`` of its trace (nao_lab.rewards.getup) minus the configured penalties for fouls, time
with no ground contact (hops that exploit the contact model) and nothing else.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, replace
from enum import StrEnum
from pathlib import Path
from typing import ClassVar, Optional

import numpy as np

from nao_lab.behaviours.slots import AfterMove, PoseMove, SlotBehaviour, SlotPlayer
from nao_lab.envs.nao_env import NaoEnv, Term
from nao_lab.rewards.getup import (PER_STEP, GetUpReward, GetUpRewardSettings, GetUpTrace, joint_speed_cost,
                                   upright)
from nao_lab.rewards.margins import NO_BOXES_MET, near_foul_mm
from nao_lab.plots import pyplot, save
from nao_lab.robot.facts import STANDING_HEAD_HEIGHT
from nao_lab.settings import CONF, choices, coerce_fields, defaults_from, within
from nao_lab.sim.poses import Pose, StartPoseName, check_start, named_joint_angles
from nao_lab.stats import wilson_interval
from nao_lab.tasks.kind import Figure, Motion, TaskKind


class Fall(StrEnum):
    back = "back"
    front = "front"
    either = "either"  # the environment (a policy's episodes): back or front, drawn per episode


class Start(StrEnum):
    fall = "fall"  # a real fall from standing
    placed = "placed"  # put down lying
    fall_zero = "fall_zero"  # a real fall, then FC Portugal's Get_Up state 0 (its Zero pose until calm)


# cycles of the move to after_pose planned at once: a world that steps them in one exchange (the lean
# league world) saves a round trip a cycle; an episode ending inside them steps at most this many too many
AHEAD = 25
FALLS = {("fall", "back"): "fall_back", ("fall", "front"): "fall_forward",
         ("placed", "back"): "lying_face_up", ("placed", "front"): "lying_face_down",
         ("fall_zero", "back"): "fall_back_zero", ("fall_zero", "front"): "fall_forward_zero"}
FALL_OF_POSE = {pose: Fall(side) for (_, side), pose in FALLS.items()}


@dataclass(frozen=True)
@defaults_from("task/getup")
class GetUpSettings:
    """Knobs of the get-up task: the ``task`` group's schema for ``task=getup``, defaults from
    ``conf/task/getup.yaml`` (which documents each)."""

    name: str = CONF  # the task (nao_lab.tasks.TASKS)
    fall: Fall = CONF
    start: Start = CONF
    timeout: float = within(CONF, 0.0, 600.0, open_lo=True)  # s after the behaviour starts (600 s: 30,000 cycles)
    standing_height: Optional[float] = CONF  # m, head standing (None: the robot's, its simulator's standing_head_height)
    stand_tolerance: float = CONF  # m below standing_height that still counts as standing
    stand_ceiling: Optional[float] = CONF  # m above standing_height beyond which the head is in the air, not standing (None: no limit)
    stand_hold: float = within(CONF, 0.0, 600.0)  # s of standing (head high, torso upright) to count as a stable stand
    after_pose: Pose = CONF  # pose held once the behaviour is over
    after_move: AfterMove = CONF  # how the joints reach it
    still_time: float = within(CONF, 0.0, 600.0)  # s: a robot lying still this long after the behaviour ends the episode
    foul_penalty: float = CONF  # fitness lost per self-collision foul
    airborne_penalty: float = CONF  # fitness lost per second with no body part on the ground
    time_floor: float = CONF  # s: the rewards see max(dt, time_floor), so a stand faster than this earns no more
    near_foul_depth: float = CONF  # m of self-penetration (beyond resting overlap) that is still free of near_foul_penalty
    near_foul_penalty: float = CONF  # fitness lost per mm of penetration beyond near_foul_depth (0 = off)
    sway_penalty: float = CONF  # fitness lost per radian of the torso's largest tilt during the stand hold (0 = off)
    observe_time: bool = CONF  # a policy's observation: the time since the episode began joins it
    extra_starts: tuple[StartPoseName, ...] = CONF  # a policy's other start poses (crouching, half_crouching, sitting), beside the fall
    extra_share: float = CONF  # the share of a policy's episodes that start from one of extra_starts

    # what a behaviour file records of the episode it was made for (nao_lab.behaviours.xml_io)
    RECORDED: ClassVar[tuple[str, ...]] = ("fall", "start", "after_pose", "after_move")

    def __post_init__(self) -> None:
        coerce_fields(self, "task")
        if self.name != "getup":
            raise ValueError(f"task.name={self.name!r}: these are the get-up's settings")
        if self.stand_ceiling is not None and not self.stand_ceiling >= 0:
            raise ValueError(f"task.stand_ceiling={self.stand_ceiling} must be >= 0 m (null: no limit)")
        for key in ("stand_hold", "still_time", "stand_tolerance", "foul_penalty", "airborne_penalty", "time_floor",
                    "near_foul_depth", "near_foul_penalty", "sway_penalty"):
            if not getattr(self, key) >= 0:
                raise ValueError(f"task.{key}={getattr(self, key)} must be >= 0")
        if self.standing_height is not None and not self.standing_height > 0:
            raise ValueError(f"task.standing_height={self.standing_height} must be > 0 m")
        bad = [str(x) for x in self.extra_starts if str(x) not in StartPoseName.__members__]
        if bad:
            raise ValueError(f"task.extra_starts: {bad[0]!r} is no start pose: choose from {choices(StartPoseName)}")
        if not 0 <= self.extra_share <= 1:
            raise ValueError(f"task.extra_share={self.extra_share} must be within [0, 1]")

    @property
    def standing(self) -> float:
        """m: the head height a stand is judged against: ``standing_height``, or where it is None
        (the robot's own) and no world has said it yet, a NAO's (``robot/facts.py``)."""
        return self.standing_height if self.standing_height is not None else STANDING_HEAD_HEIGHT

    @property
    def start_pose(self) -> str:
        """The world's start pose (``fall=either``: the back's; ``start_poses`` lists both)."""
        return self.start_poses[0]

    @property
    def start_poses(self) -> tuple[str, ...]:
        falls = (Fall.back, Fall.front) if self.fall == Fall.either else (self.fall,)
        return tuple(FALLS[(self.start, f)] for f in falls)

    @property
    def ball(self) -> bool:
        return False

    # what the rest of nao-lab asks of any task's settings (nao_lab.tasks)
    targeted = False  # no target per trial
    behaviour_pose = None  # a behaviour starts from the fall, not from a pose of the task's

    @property
    def draws(self) -> bool:
        """Does the task itself draw anything per trial (beside the server's noise)? A fall does not."""
        return False

    def noiseless(self) -> "GetUpSettings":
        """These settings without the task's own noise (it has none)."""
        return self


@dataclass(frozen=True)
class GetUpOutcome:
    """One episode's result: plain numbers, picklable, what evaluators hand back."""

    fitness: float
    reward: float
    stood: bool
    dt: float  # s until standing (or the motion's duration)
    final_height: float
    fouls: int
    airborne: float
    cycles: int
    sim_failed: bool
    deepest: float = NO_BOXES_MET  # m, the deepest self-penetration beyond resting overlap (a foul's margin)
    sway: float = 0.0  # rad, the torso's largest tilt while held standing

    @property
    def success(self) -> bool:
        return self.stood

    @property
    def score(self) -> float:
        """The time to stand (s) of a trial that stood (NaN otherwise): a learning curve's score."""
        return float(self.dt) if self.stood else math.nan


def summarise(outs: list[GetUpOutcome]) -> dict:
    """Table 5.1's figures over trials: success rate (95% Wilson interval), mean time to stand
    over the successful trials, fouls per trial."""
    n = len(outs)
    wins = [o for o in outs if o.stood]
    return {
        "trials": n,
        "success_rate": len(wins) / n if n else 0.0,
        "success_ci95": list(wilson_interval(len(wins), n)),
        "duration_mean": float(np.mean([o.dt for o in wins])) if wins else None,
        "fouls_mean": float(np.mean([o.fouls for o in outs])) if n else 0.0,
        # fouls of the get-up itself: a robot that fell back fouls as the after pose folds it on the ground
        "fouls_mean_stood": float(np.mean([o.fouls for o in wins])) if wins else None,
        # how close the trials came to a foul: the 2019 rule fouls beyond 4 mm
        "penetration_max_mm": round(1000 * max(o.deepest for o in outs), 2) if n else None,
    }


class StandJudge:
    """What "stood up" means, for the slot episode and the environment alike: the head at least
    ``standing_height - stand_tolerance`` high with the torso upright (its axis within 30 degrees
    of vertical: ground truth, as the accelerometer jitters under noise and would delay the stand
    it is meant to confirm), held ``stand_hold`` seconds; and what "lying still" means: the head
    below that height and within 1 cm of where it was (gyros jitter under noise) for ``still_time``."""

    UPRIGHT = 0.866  # cos 30 degrees

    def __init__(self, s: GetUpSettings, cycle: float) -> None:
        self.cycle = cycle
        self.threshold = s.standing - s.stand_tolerance
        self.ceiling = math.inf if s.stand_ceiling is None else s.standing + s.stand_ceiling  # above: in the air
        self.stand_cycles = max(1, round(s.stand_hold / cycle))
        self.still_cycles = round(s.still_time / cycle)
        self.reset()

    def reset(self) -> None:
        self.up_run = self.still_run = 0
        self.tilt_max = self.sway = 0.0
        self.still_from = -1.0
        self.stood_at: float | None = None  # s from the start to the first cycle of the held stand
        self.standing = False  # this cycle counts toward a stand (head high, torso upright)

    def observe(self, k: int, h: float, cos_tilt: float) -> bool:
        """Cycle ``k`` (1-based) with head height ``h`` (m) and the torso's cos tilt: has the
        robot now stood stably?"""
        self.standing = self.threshold <= h <= self.ceiling and cos_tilt > self.UPRIGHT
        if self.standing:
            self.up_run += 1
            self.tilt_max = max(self.tilt_max, math.acos(min(1.0, cos_tilt)))
        else:
            self.up_run, self.tilt_max = 0, 0.0
        if self.up_run >= self.stand_cycles and self.stood_at is None:
            self.stood_at, self.sway = (k - self.up_run + 1) * self.cycle, self.tilt_max
        return self.stood_at is not None

    def lying_still(self, h: float) -> bool:
        """Has the robot lain still for ``still_time`` (call once a cycle while it may)?"""
        if h < self.threshold and abs(h - self.still_from) < 0.01:
            self.still_run += 1
        else:
            self.still_from, self.still_run = h, 0
        return self.still_run >= self.still_cycles


def score(trace: GetUpTrace, s: GetUpSettings, r: GetUpRewardSettings) -> tuple[float, float]:
    """(fitness, reward): the configured reward minus the penalties. Maximised.

    With ``time_floor`` > 0 the reward sees the stand's time as at least that: once a get-up is
    fast enough, only standing more often raises the fitness (a shaping of ours, beyond the
    dissertation's equations: with eq. 5.7 alone, 9 points of success rate are worth what
    0.1 s of speed is, and a noisy search buys speed). ``near_foul_penalty`` and ``sway_penalty``
    are margins of ours too: a get-up that comes within a millimetre of a foul, or stands
    wobbling, falls or fouls in some noisy trials, and the count of those is too coarse a
    signal for the search once most trials succeed."""
    if s.time_floor > 0 and trace.dt < s.time_floor:
        trace = replace(trace, dt=s.time_floor)
    reward = r.score(trace, standing=s.standing, tolerance=s.stand_tolerance, limit=s.timeout)
    fitness = reward
    for term in penalties(trace, s).values():  # in order, one at a time: the same float as written out
        fitness += term
    return fitness, reward


def penalties(trace: GetUpTrace, s: GetUpSettings) -> dict[str, float]:
    """The fitness's penalty terms, signed, one per weight of the task: what the slot episode's
    score and the environment's return both take off (the environment charges ``fouls`` as they
    happen, the rest at the episode's end)."""
    return {"fouls": -(s.foul_penalty * trace.fouls), "airborne": -(s.airborne_penalty * trace.airborne),
            "near_foul": -(s.near_foul_penalty * near_foul_mm(trace.deepest, s.near_foul_depth)),
            "sway": -(s.sway_penalty * trace.sway)}


def check_reward(r, neural: bool = False) -> GetUpRewardSettings:
    """``r`` if it is a get-up reward for this path (a slot behaviour's episode has one score at
    its end, so the per-step rewards are the policy's); one line saying which are otherwise."""
    if not isinstance(r, GetUpRewardSettings):
        raise ValueError(f"reward={r.name} is not a get-up reward: choose one of {choices(GetUpReward)}")
    if r.stand_to_timeout and not r.per_step:
        raise ValueError(f"reward.stand_to_timeout is for the per-step rewards; reward={r.name} is paid once")
    if r.per_step and not neural:
        raise ValueError(f"reward={r.name} is a per-step reward, for a policy (optimiser=ppo); a slot behaviour is "
                         f"scored once: choose one of {', '.join(x.value for x in GetUpReward if x.value not in PER_STEP)}")
    return r


def check_settings(s: GetUpSettings, neural: bool = False) -> None:
    if s.fall == Fall.either and not neural:
        raise ValueError("task.fall=either draws a side per episode, for a policy (optimiser=ppo); a slot "
                         "behaviour gets up from one side: choose back or front")
    if s.extra_starts and not neural:
        raise ValueError("task.extra_starts are a policy's (optimiser=ppo); a slot behaviour starts from its fall")


class GetUpTask:
    """Plays slot behaviours through the get-up's episode (``GetUpEpisode``) in one environment,
    every joint driven (``tasks.slot_env``): the behaviour's slots, then the move to ``after_pose``
    and its hold. The episode judges and scores; this only chooses each cycle's targets."""

    def __init__(self, env: NaoEnv) -> None:
        if env.action_mode != "targets_all" or not isinstance(env.task, GetUpEpisode):
            raise ValueError("a slot get-up drives every joint through the get-up's episode: build its NaoEnv with "
                             "nao_lab.tasks.slot_env")
        self.env, self.settings = env, env.task.settings
        check_reward(env.task.reward_settings)  # a slot behaviour is scored once: no per-step reward
        self.cycle = env.sim.cycle
        self._after = PoseMove.for_robot(env.robot, np.degrees(named_joint_angles(env.robot, self.settings.after_pose)),
                                         self.cycle, self.settings.after_move)

    def run(self, behaviour: SlotBehaviour, seed: int) -> GetUpOutcome:
        env, cycle = self.env, self.cycle
        env.reset(seed=seed, options={"motion": Motion(behaviour.cycles(cycle), behaviour.duration)})
        episode, sim = env.task, env.sim
        if behaviour.gains:  # its own PD gains (searched with it), for this episode
            sim.use_gains(behaviour.gains)
        player = SlotPlayer(behaviour, env.robot, cycle)
        player.start(np.radians(sim.last.q))
        self._after.reset()
        recording = env.recording
        plan: deque = deque()  # the coming cycles (targets, slot, acting), planned before they are taken
        while True:
            if not plan:
                plan.extend(self._plan(player, sim))
                if len(plan) > 1:  # a world that can step them in one exchange does (the lean league world)
                    env.lookahead([targets for targets, _, _ in plan])
            targets, slot, acting = plan.popleft()
            if recording:
                env.annotate(slot=slot)
            episode.acting(acting)
            if any(env.drive(targets)):  # the environment clips to the ranges
                return episode.outcome

    def _plan(self, player: SlotPlayer, sim) -> list:
        """The next cycles whose targets read no perception: the slots' to their end; then the
        move to ``after_pose`` from the angles sensed when it begins, ``AHEAD`` cycles at a time
        (``fcp`` reads the angles every cycle: one). Each cycle: (targets deg, the slot it plays
        (-1: none), whether the behaviour is over)."""
        out = []
        while not player.done:
            slot = player.slot_index
            out.append((np.degrees(player.targets()), slot, player.done))
        if out:
            return out
        n = 1 if self.settings.after_move == "fcp" else AHEAD
        return [(self._after.targets(sim.last.q, sim.in_flight_deg), -1, True) for _ in range(n)]


class GetUpEpisode:
    """The get-up's episode, as a ``NaoEnv`` task: the one definition that a slot behaviour's
    trials (``GetUpTask``), a policy's (the PPO path, ``PolicyRunner``) and the Gymnasium id play.

    The robot starts after a fall (``fall``; ``either``: back or front drawn per episode; with
    ``extra_starts``, another start pose in ``extra_share`` of a policy's episodes). The episode
    ends (terminated) once the robot has stood stably, or lies still for ``still_time`` (stuck),
    both judged by ``StandJudge``; for a slot behaviour (``reset(options={"motion": Motion})``)
    lying still counts only once its slots are over (``acting``) and the episode ends itself at
    ``timeout``, a policy's is truncated there by the environment.

    Observation terms (after the base environment's): the head height (m) and the world's up axis
    in the torso frame (what the accelerometer estimates at rest), and with ``observe_time`` the
    time since the episode began (s). Reward (``reward``): a per-step equation every cycle (a
    policy's), or a sparse one (eq. 5.4-5.7) once, on the episode's last step; the foul penalty
    on the cycle a foul begins; the shaping terms with weight > 0; at the end the score's other
    penalties (``penalties``: airborne, near foul, sway). So with a sparse reward and no shaping
    the return is the outcome's fitness, the one ``score`` gives. ``info`` carries each term as
    ``reward_<name>``, summing to the reward; ``outcome`` is the last finished episode's.
    """

    def __init__(self, settings: GetUpSettings, reward: GetUpRewardSettings | None = None) -> None:
        self.settings, self.reward_settings = settings, check_reward(reward or GetUpRewardSettings(), neural=True)
        self.observation_terms = [
            Term("head_height", [0.0], [2.0], lambda p: np.array([p.head_pos[2]])),  # m: a T1's stands at 1.06
            Term("up", [-1.0] * 3, [1.0] * 3, lambda p: np.asarray(p.torso_rot[2, :], float)),
        ]
        if settings.observe_time:  # a clock: what lets a policy play a timed key-frame motion (a slot teacher's)
            self.observation_terms.append(Term("time", [0.0], [settings.timeout], lambda p: np.array([p.time])))
        self.env: NaoEnv | None = None
        self.judge: StandJudge | None = None
        self._motion: Motion | None = None
        self._motion_over = True
        self._heights: list[float] = []
        self._h_last = self._h_best = 0.0
        self._done = False
        self._k = 0
        self._airborne = 0
        self._trace: GetUpTrace | None = None  # the finished episode's, as ``score`` scores it
        self.pose: str | None = None  # this episode's start pose (start_pose)
        self.outcome: GetUpOutcome | None = None  # the last finished episode's

    def start_pose(self, rng: np.random.Generator) -> str:
        """This episode's start: a fall (either side: drawn), or with ``extra_share`` one of ``extra_starts``."""
        s = self.settings
        extra = s.extra_starts and (s.extra_share >= 1 or rng.random() < s.extra_share)
        poses = tuple(str(x) for x in s.extra_starts) if extra else s.start_poses
        self.pose = poses[int(rng.integers(len(poses)))] if len(poses) > 1 else poses[0]
        return self.pose

    @property
    def side(self) -> Fall | None:
        """The side this episode's robot fell to (None for an extra start): what a residual policy's
        reference is chosen by."""
        return FALL_OF_POSE.get(self.pose)

    def on_reset(self, env: NaoEnv, p) -> None:
        self.env = env
        if self.settings.standing_height is None:  # the robot's own: the world knows it once it has started
            self.settings = replace(self.settings, standing_height=env.sim.standing_head_height)
        if self.judge is None:
            self.judge = StandJudge(self.settings, env.sim.cycle)
        self.judge.reset()
        self._motion = env.reset_options.get("motion")
        self._motion_over = self._motion is None  # a policy may lie still at any time
        self._limit = env.max_cycles or round(self.settings.timeout / env.sim.cycle)
        h = float(p.head_pos[2])
        # the heights the rewards see: a slot behaviour's while its slots play, a policy's from the start
        self._heights = [] if self._motion is not None else [h]
        self._h_last = self._h_best = h
        self._done, self._k, self._airborne, self.outcome = False, 0, 0, None

    def acting(self, over: bool) -> None:
        """A slot behaviour's player says, before each step, whether its slots are over."""
        self._motion_over = over

    def reward(self, p, truncating: bool = False) -> tuple[float, dict[str, float]]:
        s, r, judge = self.settings, self.reward_settings, self.judge
        self._k += 1
        h = float(p.head_pos[2])
        if self._motion is None or self._k <= self._motion.cycles:
            self._heights.append(h)
        self._h_last = h
        if not p.touching():
            self._airborne += 1
        cos_tilt = float(p.torso_rot[2, 2])
        failed = bool(p.sim_failed)  # a failed simulation judges nothing
        stood = not failed and judge.observe(self._k, h, cos_tilt)
        stuck = not failed and not stood and self._motion_over and judge.lying_still(h)
        # a slot behaviour's episode ends itself at the timeout; a policy's is truncated there
        timed_out = self._motion is not None and self._k >= self._limit
        self._done = stood or stuck or timed_out
        terms: dict[str, float] = {}
        if r.per_step:
            terms[r.name.value] = r.step(h, self._h_best, judge.standing, s.standing)
        self._h_best = max(self._h_best, h)
        if r.upright_weight > 0:
            terms["upright"] = r.upright_weight * upright(cos_tilt)
        if r.joint_speed_weight > 0:
            terms["joint_speed"] = -r.joint_speed_weight * joint_speed_cost(p.qd)
        if p.fouls:
            terms["fouls"] = -s.foul_penalty * len(p.fouls)
        if stood and r.per_step and r.stand_to_timeout:
            terms["stand_to_timeout"] = r.rest_of_stand(self._limit - self._k, s.standing)
        if self._done or truncating or failed:
            self.outcome = self._finish(failed)
            if not r.per_step:
                terms[r.name.value] = self.outcome.reward
            charged = penalties(self._trace, s)  # the score's; fouls were charged as they happened
            for name in ("airborne", "near_foul", "sway"):
                if charged[name] and not failed:
                    terms[name] = charged[name]
        return float(sum(terms.values())), terms

    def _finish(self, failed: bool) -> GetUpOutcome:
        """The episode's outcome (dt: the time to stand; else a slot behaviour's duration, or the
        policy's episode's length)."""
        judge, env = self.judge, self.env
        stood = judge.stood_at is not None
        cycle = env.sim.cycle
        if stood:
            dt = judge.stood_at
        else:
            dt = self._motion.duration if self._motion is not None else self._k * cycle
        trace = GetUpTrace(tuple(self._heights) or (self._h_last,), self._h_last, stood, float(dt), env.fouls,
                           self._airborne * cycle, max(env.sim.deepest_penetration, NO_BOXES_MET), judge.sway)
        self._trace = trace
        r = self.reward_settings
        sparse = r if not r.per_step else GetUpRewardSettings()  # a per-step run's episodes scored as eq. 5.7
        fitness, reward = score(trace, self.settings, sparse)
        if failed or not math.isfinite(fitness):
            fitness = reward = float("nan")
        return GetUpOutcome(fitness, reward, stood, float(dt), trace.final_height, trace.fouls, trace.airborne, self._k,
                            failed, trace.deepest, judge.sway)

    def terminated(self, p) -> bool:
        return self._done


def describe(f: dict) -> str:
    """One log line of the get-up's figures (``summarise``'s)."""
    lo, hi = f["success_ci95"]
    dur = f"{f['duration_mean']:.3f} s" if f["duration_mean"] else "-"
    deepest = f["penetration_max_mm"]
    measured = deepest is not None and math.isfinite(deepest)  # a league server's world reports no contacts
    return (f"success {100 * f['success_rate']:.1f}% (95% CI {100 * lo:.1f}-{100 * hi:.1f}%) over {f['trials']} trials, "
            f"mean time to stand {dur}, fouls {f['fouls_mean']:.3f} per trial "
            f"({f['fouls_mean_stood'] or 0:.3f} in the trials that stood), "
            + (f"deepest self-penetration {deepest:.1f} mm beyond resting overlap" if measured
               else "self-penetration not measured (the league's server reports no contacts)"))


def plot_distribution(out: Path, outcomes: list[GetUpOutcome], title: str) -> Path | None:
    """An evaluation's distribution: the time to stand of the successful trials, and the head's
    height at the end of each trial (stood or not)."""
    if not outcomes:
        return None
    plt = pyplot()
    times = [o.dt for o in outcomes if o.stood]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4))
    if times:
        ax.hist(times, bins=min(40, max(5, len(times) // 10)), color="tab:blue")
    rate = 100 * len(times) / len(outcomes)
    ax.set_xlabel("time to stand (s), successful trials")
    ax.set_ylabel("trials")
    heights = [[o.final_height for o in outcomes if o.stood == s and math.isfinite(o.final_height)] for s in (True, False)]
    bx.hist(heights, bins=30, stacked=True, color=["tab:blue", "tab:red"], label=["stood", "did not"])
    bx.set_xlabel("head height at the episode's end (m)")
    bx.legend(fontsize=8)
    fig.suptitle(f"{title}: {rate:.1f}% of {len(outcomes)} trials stood"
                 + (f", mean {np.mean(times):.3f} s" if times else ""), fontsize=10)
    return save(fig, Path(out))


def check(settings: GetUpSettings, reward, robot, neural: bool = False) -> None:
    if reward is not None:  # None: the episode's default, eq. 5.7
        check_reward(reward, neural)
    check_settings(settings, neural)
    for pose in settings.start_poses:  # the robot can start there (a league robot: the monitor's placements)
        check_start(robot, pose, "task.start")
    named_joint_angles(robot, settings.after_pose)  # and hold this pose after


def failed() -> GetUpOutcome:
    nan = math.nan
    return GetUpOutcome(nan, nan, False, nan, nan, 0, 0.0, 0, True)


TASK = TaskKind(
    name="getup", title="get-up", settings=GetUpSettings, reward=GetUpRewardSettings, headline="success_rate",
    table=(Figure("success_rate", "success (%)", 100.0, "{:.1f}"),
           Figure("duration_mean", "time to stand (s)", 1.0, "{:.3f}", higher_is_better=False)),
    score_label="time to stand (s)", slot_task=GetUpTask, env_task=GetUpEpisode, check=check, failed=failed,
    summarise=summarise, describe=describe, plot=plot_distribution)
