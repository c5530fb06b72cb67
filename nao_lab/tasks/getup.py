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
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.rewards.getup import GetUpReward, GetUpRewardSettings, GetUpTrace
from nao_lab.rewards.margins import NO_BOXES_MET, near_foul_mm
from nao_lab.recorders.records import outcome_terms
from nao_lab.settings import choices, coerce_fields
from nao_lab.sim.poses import Pose, named_joint_angles
from nao_lab.stats import wilson_interval


class Fall(StrEnum):
    back = "back"
    front = "front"


class Start(StrEnum):
    fall = "fall"  # a real fall from standing
    placed = "placed"  # put down lying
    fall_zero = "fall_zero"  # a real fall, then FC Portugal's Get_Up state 0 (its Zero pose until calm)


FALLS = {("fall", "back"): "fall_back", ("fall", "front"): "fall_forward",
         ("placed", "back"): "lying_face_up", ("placed", "front"): "lying_face_down",
         ("fall_zero", "back"): "fall_back_zero", ("fall_zero", "front"): "fall_forward_zero"}


@dataclass(frozen=True)
class GetUpSettings:
    """Knobs of the get-up task: the ``task`` group's schema for ``task=getup``, defaults as
    ``conf/task/getup.yaml`` (which documents each; tests compare)."""

    name: str = "getup"  # the task (nao_lab.tasks.TASKS)
    fall: Fall = Fall.back
    start: Start = Start.fall
    timeout: float = 10.0  # s after the behaviour starts
    standing_height: float = 0.54  # m, head standing
    stand_tolerance: float = 0.02  # m below standing_height that still counts as standing
    stand_hold: float = 0.5  # s of standing (head high, torso upright) to count as a stable stand
    after_pose: Pose = Pose.zero  # pose held once the behaviour is over
    after_move: AfterMove = AfterMove.harmonised  # how the joints reach it
    still_time: float = 1.0  # s: a robot lying still this long after the behaviour ends the episode
    foul_penalty: float = 0.5  # fitness lost per self-collision foul
    airborne_penalty: float = 2.0  # fitness lost per second with no body part on the ground
    time_floor: float = 0.0  # s: the rewards see max(dt, time_floor), so a stand faster than this earns no more
    near_foul_depth: float = 0.0  # m of self-penetration (beyond resting overlap) that is still free of near_foul_penalty
    near_foul_penalty: float = 0.0  # fitness lost per mm of penetration beyond near_foul_depth (0 = off)
    sway_penalty: float = 0.0  # fitness lost per radian of the torso's largest tilt during the stand hold (0 = off)

    # what a behaviour file records of the episode it was made for (nao_lab.behaviours.xml_io)
    RECORDED: ClassVar[tuple[str, ...]] = ("fall", "start", "after_pose", "after_move")

    def __post_init__(self) -> None:
        coerce_fields(self, "task")
        if self.name != "getup":
            raise ValueError(f"task.name={self.name!r}: these are the get-up's settings")
        if not self.timeout > 0:
            raise ValueError(f"task.timeout={self.timeout} must be > 0 s")
        for key in ("stand_hold", "still_time", "stand_tolerance", "foul_penalty", "airborne_penalty", "time_floor",
                    "near_foul_depth", "near_foul_penalty", "sway_penalty"):
            if not getattr(self, key) >= 0:
                raise ValueError(f"task.{key}={getattr(self, key)} must be >= 0")
        if not self.standing_height > 0:
            raise ValueError(f"task.standing_height={self.standing_height} must be > 0 m")

    @property
    def start_pose(self) -> str:
        return FALLS[(self.start, self.fall)]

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
    near = near_foul_mm(trace.deepest, s.near_foul_depth)
    fitness = (reward - s.foul_penalty * trace.fouls - s.airborne_penalty * trace.airborne
               - s.near_foul_penalty * near - s.sway_penalty * trace.sway)
    return fitness, reward


def check_reward(r) -> GetUpRewardSettings:
    """``r`` if it is a get-up reward; one line saying which are otherwise."""
    if not isinstance(r, GetUpRewardSettings):
        raise ValueError(f"reward={r.name} is not a get-up reward: choose one of {choices(GetUpReward)}")
    return r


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
        stand_cycles = round(s.stand_hold / cycle)
        still_cycles = round(s.still_time / cycle)
        threshold = s.standing_height - s.stand_tolerance
        up_run = still_run = airborne = 0
        tilt_max = sway = 0.0
        still_from = -1.0
        stood_at = None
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
            # upright: the torso's axis within 30 degrees of vertical (ground truth; the accelerometer
            # jitters under noise and would delay the stand it is meant to confirm)
            cos_tilt = p.torso_rot[2, 2]
            if h >= threshold and cos_tilt > 0.866:
                up_run += 1
                tilt_max = max(tilt_max, math.acos(min(1.0, cos_tilt)))
            else:
                up_run, tilt_max = 0, 0.0
            if up_run >= stand_cycles:
                stood_at, sway = (k - up_run + 1) * cycle, tilt_max
                break
            if player.done:  # lying still: the head stays within 1 cm (gyros jitter under noise)
                if h < threshold and abs(h - still_from) < 0.01:
                    still_run += 1
                else:
                    still_from, still_run = h, 0
                if still_run >= still_cycles:
                    break
        stood = stood_at is not None
        dt = stood_at if stood else behaviour.duration
        trace = GetUpTrace(tuple(heights) or (info["head_height"],), float(info["head_height"]), stood, float(dt),
                           int(info["fouls"]), airborne * cycle, max(sim.deepest_penetration, NO_BOXES_MET), sway)
        fitness, reward = score(trace, s, self.reward)
        failed = bool(info["sim_failed"])
        if failed or not math.isfinite(fitness):
            fitness, reward = float("nan"), float("nan")
        outcome = GetUpOutcome(fitness, reward, stood, float(dt), trace.final_height, trace.fouls, trace.airborne, k,
                               failed, trace.deepest, sway)
        env.end_episode(outcome_terms(outcome))  # standing, lying still or the timeout: the task's loop ends it
        return outcome
