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
from dataclasses import dataclass, replace
from enum import StrEnum
from typing import ClassVar

import numpy as np

from nao_lab.behaviours.slots import AfterMove, PoseMove, SlotBehaviour, SlotPlayer
from nao_lab.envs.nao_env import NaoEnv, Term
from nao_lab.rewards.getup import (PER_STEP, GetUpReward, GetUpRewardSettings, GetUpTrace, joint_speed_cost,
                                   upright)
from nao_lab.rewards.margins import NO_BOXES_MET, near_foul_mm
from nao_lab.recorders.records import outcome_terms
from nao_lab.settings import choices, coerce_fields, within
from nao_lab.sim.poses import Pose, StartPoseName, named_joint_angles
from nao_lab.stats import wilson_interval


class Fall(StrEnum):
    back = "back"
    front = "front"
    either = "either"  # the environment (a policy's episodes): back or front, drawn per episode


class Start(StrEnum):
    fall = "fall"  # a real fall from standing
    placed = "placed"  # put down lying
    fall_zero = "fall_zero"  # a real fall, then FC Portugal's Get_Up state 0 (its Zero pose until calm)


FALLS = {("fall", "back"): "fall_back", ("fall", "front"): "fall_forward",
         ("placed", "back"): "lying_face_up", ("placed", "front"): "lying_face_down",
         ("fall_zero", "back"): "fall_back_zero", ("fall_zero", "front"): "fall_forward_zero"}
FALL_OF_POSE = {pose: Fall(side) for (_, side), pose in FALLS.items()}


@dataclass(frozen=True)
class GetUpSettings:
    """Knobs of the get-up task: the ``task`` group's schema for ``task=getup``, defaults as
    ``conf/task/getup.yaml`` (which documents each; tests compare)."""

    name: str = "getup"  # the task (nao_lab.tasks.TASKS)
    fall: Fall = Fall.back
    start: Start = Start.fall
    timeout: float = within(10.0, 0.0, 600.0, open_lo=True)  # s after the behaviour starts (600 s: 30,000 cycles)
    standing_height: float = 0.54  # m, head standing
    stand_tolerance: float = 0.02  # m below standing_height that still counts as standing
    stand_hold: float = within(0.5, 0.0, 600.0)  # s of standing (head high, torso upright) to count as a stable stand
    after_pose: Pose = Pose.zero  # pose held once the behaviour is over
    after_move: AfterMove = AfterMove.harmonised  # how the joints reach it
    still_time: float = within(1.0, 0.0, 600.0)  # s: a robot lying still this long after the behaviour ends the episode
    foul_penalty: float = 0.5  # fitness lost per self-collision foul
    airborne_penalty: float = 2.0  # fitness lost per second with no body part on the ground
    time_floor: float = 0.0  # s: the rewards see max(dt, time_floor), so a stand faster than this earns no more
    near_foul_depth: float = 0.0  # m of self-penetration (beyond resting overlap) that is still free of near_foul_penalty
    near_foul_penalty: float = 0.0  # fitness lost per mm of penetration beyond near_foul_depth (0 = off)
    sway_penalty: float = 0.0  # fitness lost per radian of the torso's largest tilt during the stand hold (0 = off)
    observe_time: bool = False  # a policy's observation: the time since the episode began joins it
    extra_starts: tuple[StartPoseName, ...] = ()  # a policy's other start poses (crouching, half_crouching, sitting), beside the fall
    extra_share: float = 0.5  # the share of a policy's episodes that start from one of extra_starts

    # what a behaviour file records of the episode it was made for (nao_lab.behaviours.xml_io)
    RECORDED: ClassVar[tuple[str, ...]] = ("fall", "start", "after_pose", "after_move")

    def __post_init__(self) -> None:
        coerce_fields(self, "task")
        if self.name != "getup":
            raise ValueError(f"task.name={self.name!r}: these are the get-up's settings")
        for key in ("stand_hold", "still_time", "stand_tolerance", "foul_penalty", "airborne_penalty", "time_floor",
                    "near_foul_depth", "near_foul_penalty", "sway_penalty"):
            if not getattr(self, key) >= 0:
                raise ValueError(f"task.{key}={getattr(self, key)} must be >= 0")
        if not self.standing_height > 0:
            raise ValueError(f"task.standing_height={self.standing_height} must be > 0 m")
        bad = [str(x) for x in self.extra_starts if str(x) not in StartPoseName.__members__]
        if bad:
            raise ValueError(f"task.extra_starts: {bad[0]!r} is no start pose: choose from {choices(StartPoseName)}")
        if not 0 <= self.extra_share <= 1:
            raise ValueError(f"task.extra_share={self.extra_share} must be within [0, 1]")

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
        self.threshold = s.standing_height - s.stand_tolerance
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
        self.standing = h >= self.threshold and cos_tilt > self.UPRIGHT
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
    reward = r.score(trace, standing=s.standing_height, tolerance=s.stand_tolerance, limit=s.timeout)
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
    """Runs get-up episodes of slot behaviours in one environment (one world)."""

    def __init__(self, env: NaoEnv, settings: GetUpSettings, reward: GetUpRewardSettings | None = None) -> None:
        self.reward = check_reward(GetUpRewardSettings() if reward is None else reward)
        if env.action_mode != "targets_all":
            raise ValueError("the get-up task drives every joint: build its NaoEnv with action_mode='targets_all'")
        self.env, self.settings = env, settings
        self.cycle = env.sim.cycle
        self._after = PoseMove.for_robot(env.robot, np.degrees(named_joint_angles(env.robot, settings.after_pose)),
                                         self.cycle, settings.after_move)
        self._lo, self._hi = env.action_space.low, env.action_space.high

    def run(self, behaviour: SlotBehaviour, seed: int) -> GetUpOutcome:
        s, env, cycle = self.settings, self.env, self.cycle
        env.reset(seed=seed)
        sim = env.sim
        player = SlotPlayer(behaviour, env.robot, cycle)
        player.start(np.radians(sim.last.q))
        self._after.reset()
        heights: list[float] = []
        judge = StandJudge(s, cycle)
        airborne = 0
        info = {"fouls": 0, "sim_failed": False, "head_height": float(sim.last.head_pos[2])}
        limit = round(s.timeout / cycle)
        motion_cycles = behaviour.cycles(cycle)
        k = 0
        recording = env.recording
        for k in range(1, limit + 1):
            if recording:
                env.annotate(slot=-1 if player.done else player.slot_index)
            targets = np.degrees(player.targets()) if not player.done else self._after.targets(sim.last.q, sim.in_flight_deg)
            _, _, terminated, _, info = env.step(np.minimum(np.maximum(targets, self._lo), self._hi))
            p = sim.last
            h = info["head_height"]
            if k <= motion_cycles:
                heights.append(h)
            if not p.touching():
                airborne += 1
            if terminated:
                break
            if judge.observe(k, h, p.torso_rot[2, 2]):
                break
            if player.done and judge.lying_still(h):
                break
        stood = judge.stood_at is not None
        dt = judge.stood_at if stood else behaviour.duration
        trace = GetUpTrace(tuple(heights) or (info["head_height"],), float(info["head_height"]), stood, float(dt),
                           int(info["fouls"]), airborne * cycle, max(sim.deepest_penetration, NO_BOXES_MET), judge.sway)
        fitness, reward = score(trace, s, self.reward)
        failed = bool(info["sim_failed"])
        if failed or not math.isfinite(fitness):
            fitness, reward = float("nan"), float("nan")
        outcome = GetUpOutcome(fitness, reward, stood, float(dt), trace.final_height, trace.fouls, trace.airborne, k,
                               failed, trace.deepest, judge.sway)
        env.end_episode(outcome_terms(outcome))  # standing, lying still or the timeout: the task's loop ends it
        return outcome


class GetUpEnvTask:
    """The get-up as a ``NaoEnv`` task, for neural behaviours (the PPO path).

    The robot starts as the slot episode's does (``fall``; ``either``: back or front drawn per
    episode) and the policy acts every cycle. The episode ends (terminated) once the robot has
    stood stably, or lies still for ``still_time`` (stuck), both judged by ``StandJudge`` as in the
    slot episode; the environment truncates it at ``timeout``. Observation terms (after the base
    environment's): the head height (m) and the world's up axis in the torso frame (what the
    accelerometer estimates at rest), and with ``observe_time`` the time since the episode began (s). Reward (``reward``): a per-step equation every cycle, or a sparse one (a slot
    episode's score, eq. 5.4-5.7) once, on the episode's last step (terminated or truncated);
    the foul penalty on the cycle a foul begins; the shaping terms with weight > 0; at the end the
    slot score's other penalties (``penalties``: airborne, near foul, sway), so that with a sparse
    reward and no shaping the return is the slot episode's fitness. ``info`` carries each term as
    ``reward_<name>``, summing to the reward.
    """

    def __init__(self, settings: GetUpSettings, reward: GetUpRewardSettings | None = None) -> None:
        self.settings, self.reward_settings = settings, check_reward(reward or GetUpRewardSettings(), neural=True)
        self.observation_terms = [
            Term("head_height", [0.0], [1.0], lambda p: np.array([p.head_pos[2]])),
            Term("up", [-1.0] * 3, [1.0] * 3, lambda p: np.asarray(p.torso_rot[2, :], float)),
        ]
        if settings.observe_time:  # a clock: what lets a policy play a timed key-frame motion (a slot teacher's)
            self.observation_terms.append(Term("time", [0.0], [settings.timeout], lambda p: np.array([p.time])))
        self.env: NaoEnv | None = None
        self.judge: StandJudge | None = None
        self._heights: list[float] = []
        self._done = False
        self._k = 0
        self._h_best = 0.0
        self._airborne = 0
        self._trace: GetUpTrace | None = None  # the finished episode's, as the slot episode scores it
        self.pose: str | None = None  # this episode's start pose (start_pose)
        self.outcome: GetUpOutcome | None = None  # the last finished episode's, as a slot episode's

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
        if self.judge is None:
            self.judge = StandJudge(self.settings, env.sim.cycle)
        self.judge.reset()
        self._limit = env.max_cycles or round(self.settings.timeout / env.sim.cycle)
        self._heights = [float(p.head_pos[2])]
        self._h_best = float(p.head_pos[2])
        self._done, self._k, self._airborne, self.outcome = False, 0, 0, None

    def reward(self, p, truncating: bool = False) -> tuple[float, dict[str, float]]:
        s, r, judge = self.settings, self.reward_settings, self.judge
        self._k += 1
        h = float(p.head_pos[2])
        self._heights.append(h)
        cos_tilt = float(p.torso_rot[2, 2])
        stood = judge.observe(self._k, h, cos_tilt)
        if not p.touching():
            self._airborne += 1
        stuck = not stood and judge.lying_still(h)
        self._done = stood or stuck
        terms: dict[str, float] = {}
        if r.per_step:
            terms[r.name.value] = r.step(h, self._h_best, judge.standing, s.standing_height)
        self._h_best = max(self._h_best, h)
        if r.upright_weight > 0:
            terms["upright"] = r.upright_weight * upright(cos_tilt)
        if r.joint_speed_weight > 0:
            terms["joint_speed"] = -r.joint_speed_weight * joint_speed_cost(p.qd)
        if p.fouls:
            terms["fouls"] = -s.foul_penalty * len(p.fouls)
        if stood and r.per_step and r.stand_to_timeout:
            terms["stand_to_timeout"] = r.rest_of_stand(self._limit - self._k, s.standing_height)
        if self._done or truncating or p.sim_failed:
            self.outcome = self._finish(p)
            if not r.per_step:
                terms[r.name.value] = self.outcome.reward
            charged = penalties(self._trace, s)  # the slot score's; fouls were charged as they happened
            for name in ("airborne", "near_foul", "sway"):
                if charged[name] and not p.sim_failed:
                    terms[name] = charged[name]
        return float(sum(terms.values())), terms

    def _finish(self, p) -> GetUpOutcome:
        """The episode's outcome, as ``GetUpTask.run`` records a slot episode's (dt: the time to
        stand, or the episode's length)."""
        judge, env = self.judge, self.env
        stood = judge.stood_at is not None
        cycle = env.sim.cycle
        dt = judge.stood_at if stood else self._k * cycle
        trace = GetUpTrace(tuple(self._heights), self._heights[-1], stood, float(dt), env.fouls,
                           self._airborne * cycle, max(env.sim.deepest_penetration, NO_BOXES_MET), judge.sway)
        self._trace = trace
        r = self.reward_settings
        sparse = r if not r.per_step else GetUpRewardSettings()  # a per-step run's episodes scored as eq. 5.7
        fitness, reward = score(trace, self.settings, sparse)
        if p.sim_failed:
            fitness = reward = float("nan")
        return GetUpOutcome(fitness, reward, stood, float(dt), trace.final_height, trace.fouls, trace.airborne, self._k,
                            bool(p.sim_failed), trace.deepest, judge.sway)

    def terminated(self, p) -> bool:
        return self._done
