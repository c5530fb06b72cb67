"""The kick and the targeted kick (dissertation chapters 6 and 7).

Scene (``KickScene``): a 30 x 20 m field; the robot stands at ``robot_position`` (field
coordinates, facing +x) in ``stance``; the ball lies on the ground at ``ball_offset`` from
the kicking foot's centre, in the robot's frame (x forward, y left), plus ``ball_noise``
(Gaussian, per axis) standing in for the imprecision of walking up to it: the dissertation
walked there with its team's walking controller, nao-lab places the robot. A placement off
the field or inside the robot is refused with a one-line error; a noisy draw that would put
the ball inside the foot is drawn again.

Episode (``KickTask.run``): hold the stance ``settle_time`` seconds with the ball in place
(``approach=walk``: the ball lies ``approach_distance`` further ahead and the robot walks to it
with ``approach_gait``, steering its kicking foot to the ball's kick place, until the ball's gap
is within ``switch_distance`` at ``switch_phase`` of the stride: the dissertation's setup, "the agent
walks to the ball using FC Portugal's walking controllers"), play the behaviour, return to the stance (``after_move``: each joint at its top speed; a kick's
swing may end in that return, as the committed kick's does) and hold it until the ball is
slower than ``stop_speed`` (or, never touched, half a second after the behaviour) or
``timeout`` seconds after the behaviour began. Recorded: the ball's displacement dx, dy in the
robot's initial frame, the first foot-ball contact and the slot active then, whether the torso dropped below ``fall_height``
(the server's not-standing height) up to ``fall_watch`` seconds after the behaviour, fouls.
Once the robot has been watched that long and the ball is ``rollout_distance`` from the
torso and touches nothing of the robot, the ball rolls on alone (``PhysicsBackend.roll_ball``:
the same engine and settings, without the robot's cost: a 20 m kick rolls for about 7 s). The targeted kick adds a target drawn uniformly in
``target_box`` (relative to the robot, eq. 7.1) or fixed by ``target``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import StrEnum
from pathlib import Path
from typing import ClassVar, Optional

import numpy as np

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.gait import GaitPlayer
from nao_lab.behaviours.slots import AfterMove, PoseMove, SlotBehaviour, SlotPlayer
from nao_lab.paths import project_path
from nao_lab.envs.nao_env import NaoEnv, Term
from nao_lab.robot.model import RobotModel
from nao_lab.rewards.kick import KickReward, KickRewardSettings, KickTrace
from nao_lab.rewards.margins import NO_BOXES_MET, near_foul_mm
from nao_lab.plots import pyplot, save
from nao_lab.settings import CONF, above, at_least, choices, coerce_fields, defaults_from, within
from nao_lab.sim.poses import named_joint_angles, stance_boxes
from nao_lab.sim.simulator import Perception
from nao_lab.tasks.kind import Figure, Motion, TaskKind

STANCES = {"bent_knees": "standing_bent_knees", "zero": "standing_zero"}


UNMEASURED = -1  # s_b where the world reports no contacts (the league's server)


class KickName(StrEnum):
    kick = "kick"
    targeted_kick = "targeted_kick"  # the kick scene plus a target per episode


class Stance(StrEnum):
    bent_knees = "bent_knees"  # FC Portugal's Zero_Bent_Knees
    zero = "zero"


class Foot(StrEnum):
    rfoot = "rfoot"
    lfoot = "lfoot"


class Approach(StrEnum):
    stand = "stand"  # the robot stands behind the ball in its stance
    walk = "walk"  # it walks to the ball with a gait, then the slots take over


class TouchBy(StrEnum):
    """Which first touch of the ball makes a kick (s_b, the distance's credit)."""

    feet = "feet"  # either foot's
    kicking_foot = "kicking_foot"  # the kicking foot's only: a ball first met by the other foot is not kicked


@dataclass(frozen=True)
@defaults_from("task/kick")
class KickSettings:
    """Knobs of the kick tasks: the ``task`` group's schema for ``task=kick`` and
    ``task=targeted_kick``, defaults from ``conf/task/kick.yaml`` (which documents each)."""

    name: KickName = CONF  # kick | targeted_kick (a target per episode)
    robot_position: tuple[float, float] = CONF  # m, field coordinates of the robot's torso
    field_size: tuple[float, float] = above(CONF)  # m, length x width, centred on the field's origin
    kicking_foot: Foot = CONF  # the foot the ball lies in front of
    touch_by: TouchBy = CONF  # whose first touch is a kick: feet (either) | kicking_foot
    ball_offset: tuple[float, float] = CONF  # m, ball centre from the foot's centre, robot frame
    ball_noise: float = at_least(CONF)  # m, std of the ball offset per axis
    stance: Stance = CONF  # pose held before and after the behaviour
    after_move: AfterMove = CONF  # how the joints return to it
    settle_time: float = within(CONF, 0.0, 60.0)  # s holding the stance with the ball in place
    timeout: float = within(CONF, 0.0, 600.0, open_lo=True)  # s after the behaviour starts (600 s: 30,000 cycles)
    stop_speed: float = above(CONF)  # m/s: the ball counts as stopped below this
    fall_height: float = at_least(CONF)  # m, torso centre height below which the robot has fallen
    fall_watch: float = within(CONF, 0.0, 600.0)  # s after the behaviour during which the robot is watched for a fall
    rollout_distance: float = at_least(CONF)  # m: a ball this far from the torso, untouched, rolls on alone (0: never)
    touch_time: float = within(CONF, 0.0, 600.0)  # s: a policy's episode whose ball is still untouched this long ends (the environment)
    target_box: tuple[float, float, float, float] = CONF  # m, x_min, x_max, y_min, y_max
    target: Optional[tuple[float, float]] = CONF  # m, a fixed target (grid evaluations); None: drawn
    foul_penalty: float = at_least(CONF)  # fitness lost per self-collision foul
    fall_penalty: float = at_least(CONF)  # fitness lost when the robot falls
    near_foul_depth: float = at_least(CONF)  # m of self-penetration beyond resting overlap free of near_foul_penalty
    near_foul_penalty: float = at_least(CONF)  # fitness lost per mm beyond near_foul_depth (0: off)
    sway_penalty: float = at_least(CONF)  # fitness lost per radian of the torso's largest tilt (0: off)
    turn_penalty: float = at_least(CONF)  # fitness lost per radian of the torso's largest turn from its start heading (0: off)
    approach: Approach = CONF  # stand | walk: walk to the ball with approach_gait, then kick
    approach_gait: Optional[str] = CONF  # the gait file the robot walks with (approach=walk)
    approach_distance: tuple[float, float] = within(CONF, 0.0, 10.0)  # m, [min, max] of the ball's gap at the start
    approach_timeout: float = within(CONF, 0.0, 60.0, open_lo=True)  # s the walk may take before the slots start
    switch_distance: float = within(CONF, 0.0, 1.0)  # m of the ball's gap at which the slots take over
    switch_phase: float = within(CONF, 0.0, 1.0)  # share of the gait's stride at which they do
    switch_slow: float = within(CONF, 0.0, 2.0)  # m before the switch over which the walk's steps shrink (0: full pace)
    switch_pace: float = within(CONF, 0.0, 1.0)  # the share of the gait's step left at the switch (switch_slow > 0)

    # what a behaviour file records of the episode it was made for (nao_lab.behaviours.xml_io)
    RECORDED: ClassVar[tuple[str, ...]] = ("stance", "after_move", "kicking_foot", "ball_offset", "settle_time", "touch_by",
                                           "approach", "approach_gait", "approach_distance", "switch_distance",
                                           "switch_phase", "switch_slow", "switch_pace")

    def __post_init__(self) -> None:
        coerce_fields(self, "task")
        lo, hi = self.approach_distance
        if not lo <= hi:
            raise ValueError(f"task.approach_distance={list(self.approach_distance)} must be [min, max]")
        if self.approach == Approach.walk and not self.approach_gait:
            raise ValueError("task.approach=walk walks with a gait: give task.approach_gait=<gait xml> "
                             "(experiments/walk/best_gait.xml is the committed walk)")
        x0, x1, y0, y1 = self.target_box
        if not (x0 <= x1 and y0 <= y1):
            raise ValueError(f"task.target_box={list(self.target_box)} must be [x_min, x_max, y_min, y_max]")

    @property
    def targeted(self) -> bool:
        return self.name == KickName.targeted_kick

    @property
    def start_pose(self) -> str:
        return STANCES[self.stance]

    @property
    def ball(self) -> bool:
        return True

    @property
    def behaviour_pose(self) -> Stance:
        """The pose a behaviour starts from: the stance (its search space is built around it)."""
        return self.stance

    @property
    def draws(self) -> bool:
        """Does the task itself draw anything per trial (beside the server's noise)? The ball's
        place with ``ball_noise``, a targeted kick's target unless fixed."""
        walk_draws = self.approach == Approach.walk and self.approach_distance[0] < self.approach_distance[1]
        return self.ball_noise > 0 or (self.targeted and self.target is None) or walk_draws

    def noiseless(self) -> "KickSettings":
        """These settings with the ball where the task puts it (no ``ball_noise``; a walk-in's from the
        middle of ``approach_distance``)."""
        middle = sum(self.approach_distance) / 2
        return replace(self, ball_noise=0.0, approach_distance=(middle, middle))


@dataclass(frozen=True)
class KickOutcome:
    """One kick episode's result: plain numbers, picklable, what evaluators hand back."""

    fitness: float
    reward: float
    dx: float  # m, along the robot's initial heading
    dy: float  # m, across (left positive)
    touch_slot: int  # s_b (see nao_lab.rewards.kick)
    fell: bool
    fouls: int
    cycles: int
    sim_failed: bool
    target: tuple[float, float] | None = None
    error: float = float("nan")  # m, final ball to target (targeted kick)
    out_of_field: bool = False
    touched_by: str = ""  # the body that touched the ball first
    deepest: float = NO_BOXES_MET  # m, the deepest self-penetration beyond resting overlap (a foul's margin)
    sway: float = 0.0  # rad, the torso's largest tilt from the kick's start to the end of the fall watch
    ball_seen: bool = True  # the ball's end was seen (the league server's vision loses a ball a fallen robot cannot see: dx, dy NaN)
    turn: float = 0.0  # rad, the torso's largest turn from its start heading while within 60 deg of upright

    @property
    def success(self) -> bool:
        """A clean kick: the ball touched by a foot (where contacts are measured), sent forward,
        no fall and no foul."""
        touched = self.touch_slot > 0 or self.touch_slot == UNMEASURED
        return touched and self.dx > 0 and not self.fell and self.fouls == 0

    @property
    def score(self) -> float:
        """The distance (m) the ball went, or a targeted kick's error: a learning curve's score."""
        return float(self.error if self.target is not None else self.dx)


def _inside_box(p: np.ndarray, centre: np.ndarray, rot: np.ndarray, half: np.ndarray, radius: float) -> bool:
    local = rot.T @ (p - centre)
    nearest = np.clip(local, -half, half)
    return float(np.linalg.norm(local - nearest)) < radius


def check_placement(robot: RobotModel, s: KickSettings) -> None:
    """Refuse a scene that cannot be set up: robot or ball off the field, ball inside the robot.

    Geometric, from the stance's kinematics (the feet flat on the ground) and the ball of the
    robot's league, so it runs before any world is built."""
    L, W = s.field_size
    rx, ry = s.robot_position
    if not (abs(rx) <= L / 2 and abs(ry) <= W / 2):
        raise ValueError(f"task.robot_position={[rx, ry]} is off the {L:g} x {W:g} m field")
    if s.kicking_foot not in robot.feet:
        raise ValueError(f"task.kicking_foot={s.kicking_foot!r}: choose one of {', '.join(robot.feet)}")
    if not isinstance(robot, RobotModel) and s.rollout_distance > 0:
        raise ValueError(f"task.rollout_distance={s.rollout_distance}: a league robot shares the ball's world and may "
                         f"fall while the ball rolls, so its kick steps and watches every cycle (0)")
    boxes, half, radius = stance_boxes(robot, s.stance), robot.box_half, robot.ball_radius
    ground = min(float(c[2] - np.abs(r[2]) @ half[n]) for n, (c, r) in boxes.items())  # the lowest corner
    foot = boxes[s.kicking_foot][0]
    ball = np.array([foot[0] + s.ball_offset[0], foot[1] + s.ball_offset[1], ground + radius])
    bx, by = rx + ball[0], ry + ball[1]
    if not (abs(bx) <= L / 2 and abs(by) <= W / 2):
        raise ValueError(f"the ball at field ({bx:.2f}, {by:.2f}) m is off the {L:g} x {W:g} m field")
    for n, (c, r) in boxes.items():
        if _inside_box(ball, c, r, half[n], radius):
            raise ValueError(f"task.ball_offset={list(s.ball_offset)} puts the ball inside the robot's {n}")


def yaw_of(rot: np.ndarray) -> float:
    """Heading (rad) of a torso -> world rotation matrix."""
    return math.atan2(rot[1, 0], rot[0, 0])


def to_frame(world_xy, origin, yaw: float) -> np.ndarray:
    """World xy -> the frame at ``origin`` turned by ``yaw`` (x forward, y left)."""
    d = np.asarray(world_xy[:2], float) - np.asarray(origin[:2], float)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])


@dataclass
class KickScene:
    """The ball (and target) placed for one episode, and the robot's start frame."""

    origin: np.ndarray  # m, torso xy at the start, world
    yaw: float  # rad, the robot's initial heading
    ball_start: np.ndarray  # m, ball xyz, world
    target: tuple[float, float] | None  # m, relative to the robot's start, its frame

    def relative(self, world_xy: np.ndarray) -> np.ndarray:
        """World xy -> the robot's start frame (x forward, y left), relative to its start torso."""
        return to_frame(world_xy, self.origin, self.yaw)

    def world(self, xy: tuple[float, float]) -> tuple[float, float]:
        """The robot's start frame -> world xy (``relative``'s inverse)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return (float(self.origin[0] + c * xy[0] - s * xy[1]), float(self.origin[1] + s * xy[0] + c * xy[1]))

    @staticmethod
    def place(env: NaoEnv, s: KickSettings, rng: np.random.Generator) -> "KickScene":
        sim = env.sim
        now = sim.last
        yaw = yaw_of(now.torso_rot)
        names = sim.box_names
        foot = now.box_pos[names.index(s.kicking_foot)]
        c, sn = math.cos(yaw), math.sin(yaw)
        half = env.robot.box_half
        radius = sim.ball_radius
        ahead = float(rng.uniform(*s.approach_distance)) if s.approach == Approach.walk else 0.0
        for _ in range(20):  # a noisy draw inside the foot is drawn again
            off = np.asarray(s.ball_offset, float) + np.array([ahead, 0.0])
            if s.ball_noise > 0:
                off = off + rng.normal(0.0, s.ball_noise, 2)
            ball = np.array([foot[0] + c * off[0] - sn * off[1], foot[1] + sn * off[0] + c * off[1], radius])
            if not any(_inside_box(ball, now.box_pos[i], now.box_rot[i], half[n], radius)
                       for i, n in enumerate(names)):
                break
        else:
            raise ValueError(f"task.ball_offset={list(s.ball_offset)} (ball_noise {s.ball_noise}) keeps putting the ball "
                             f"inside the robot")
        origin = now.torso_pos[:2].copy()
        sim.place_ball(tuple(ball))
        target = None
        if s.targeted:
            if s.target is not None:
                target = (float(s.target[0]), float(s.target[1]))
            else:
                x0, x1, y0, y1 = s.target_box
                target = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        return KickScene(origin, yaw, ball, target)


def check_reward(s: KickSettings, r, neural: bool = False) -> KickRewardSettings:
    """``r`` if it is a reward this kick can be scored by (``neural``: a policy's episodes, which
    have no slots to gate on); one line saying why not otherwise."""
    if not isinstance(r, KickRewardSettings):
        raise ValueError(f"reward={r.name} is not a kick reward: choose one of {choices(KickReward)}")
    if r.name == KickReward.target_distance and not s.targeted:
        raise ValueError("reward=target_distance needs task=targeted_kick (it measures the distance to a target)")
    if neural and r.name == KickReward.kick_slot_gated:
        raise ValueError("reward=kick_slot_gated gates on a behaviour's slots, which a policy has none of: choose "
                         "kick_sparse (eq. 6.4) or kick_distance")
    return r


def score(trace: KickTrace, s: KickSettings, r: KickRewardSettings) -> tuple[float, float]:
    """(fitness, reward): the reward (its sign per ``SENSE``) minus the penalties. Maximised.

    ``near_foul_penalty`` and ``sway_penalty`` are margins of ours, as the get-up's: a kick's
    fouls come in the trials where it falls, and a fall is the end of a tilt that the search
    can see in every trial, not only in the few that fall."""
    reward = r.score(trace)
    fitness = r.sense * reward
    for term in penalties(trace, s).values():  # in order, one at a time: the same float as written out
        fitness += term
    return fitness, reward


def penalties(trace, s: KickSettings) -> dict[str, float]:
    """The fitness's penalty terms, signed, one per weight of the task (``trace``: a ``KickTrace``
    or an outcome): what the slot episode's score and the environment's return both take off."""
    return {"fouls": -(s.foul_penalty * trace.fouls), "fall": -(s.fall_penalty * float(trace.fell)),
            "near_foul": -(s.near_foul_penalty * near_foul_mm(trace.deepest, s.near_foul_depth)),
            "sway": -(s.sway_penalty * trace.sway), "turn": -(s.turn_penalty * trace.turn)}


class KickTask:
    """Plays slot behaviours through the kick's episode (``KickEpisode``) in one environment, every
    joint driven (``tasks.slot_env``): the stance held while the episode settles, the behaviour's
    slots, then the return to the stance. The episode judges and scores; this only chooses each
    cycle's targets."""

    def __init__(self, env: NaoEnv) -> None:
        if env.action_mode != "targets_all" or not isinstance(env.task, KickEpisode):
            raise ValueError("a slot kick drives every joint through the kick's episode: build its NaoEnv with "
                             "nao_lab.tasks.slot_env")
        self.env, self.settings = env, env.task.settings
        check_placement(env.robot, self.settings)
        self.cycle = env.sim.cycle
        self._stance = np.degrees(named_joint_angles(env.robot, self.settings.stance))
        self._back = PoseMove.for_robot(env.robot, self._stance, self.cycle, self.settings.after_move)
        self._walk = None  # the approach's gait player (approach=walk)
        if self.settings.approach == Approach.walk:
            gait = xml_io.load_gait(project_path(self.settings.approach_gait))
            self._walk = GaitPlayer(gait, env.robot, self.cycle)

    def _step(self, targets: np.ndarray) -> bool:
        return any(self.env.drive(targets))  # the environment clips to the ranges

    def run(self, behaviour: SlotBehaviour, seed: int, target: tuple[float, float] | None = None) -> KickOutcome:
        """One episode; ``target`` fixes the targeted kick's target for it (a grid evaluation)."""
        if target is not None and not self.settings.targeted:
            raise ValueError("a target is for task=targeted_kick")
        env, cycle = self.env, self.cycle
        options = {"motion": Motion(behaviour.cycles(cycle), behaviour.duration, len(behaviour.slots))}
        if target is not None:
            options["target"] = target
        env.reset(seed=seed, options=options)
        episode, sim = env.task, env.sim
        if behaviour.gains:  # its own PD gains (searched with it), for this episode
            sim.use_gains(behaviour.gains)
        if self._walk is not None and self._approach(episode, sim, behaviour):
            return episode.outcome
        while episode.settling:  # the stance held, the ball in place
            if self._step(self._stance):
                return episode.outcome
        player = SlotPlayer(behaviour, env.robot, cycle)
        player.start(np.radians(sim.last.q))
        self._back.reset()
        recording = env.recording
        while True:
            active = player.slot_index
            if recording:
                env.annotate(slot=-1 if player.done else active)
            targets = np.degrees(player.targets()) if not player.done else self._back.targets(sim.last.q, sim.in_flight_deg)
            episode.acting(active, player.done)
            if self._step(targets):
                return episode.outcome


    def _approach(self, episode: "KickEpisode", sim, behaviour: SlotBehaviour) -> bool:
        """Walk to the ball (``approach=walk``) until its gap is within the switch distance as the
        stride passes the switch phase (the behaviour's own, if it searched them; else the task's),
        or the approach's time is up; True if the episode ended on the way (a fall)."""
        s, walk = self.settings, self._walk
        distance = behaviour.switch.get("distance", s.switch_distance)
        phase = behaviour.switch.get("phase", s.switch_phase)
        slow = behaviour.switch.get("slow", s.switch_slow)
        least = behaviour.switch.get("pace", s.switch_pace)
        walk.start(sim.last.q)
        recording = self.env.recording
        while episode.settling:
            p = sim.last
            gap, bearing = episode.kick_gap(p)
            before = walk.phase
            if recording:
                self.env.annotate(slot=-1)
            # within ``slow`` of the switch the steps shrink, to ``least`` of the gait's at the switch
            pace = 1.0 if slow <= 0 else min(1.0, least + (1 - least) * max(0.0, gap - distance) / slow)
            if self._step(walk.targets(p.gyro, bearing, pace)):
                return True
            if gap <= distance and _passes(before, walk.phase, phase):
                episode.kick_begins()
        return False


def _passes(before: float, now: float, phase: float) -> bool:
    """Did a stride's phase go past ``phase`` from ``before`` to ``now`` (it wraps at 1)?"""
    return before < phase <= now if before <= now else phase > before or phase <= now


class KickWatch:
    """What a kick is, for the slot kick and the environment alike: what one episode watches each
    cycle (the torso's lowest height and largest tilt, the first foot-ball contact and the slot
    active then), when the ball has stopped or may roll on alone, and the episode's outcome
    record, scored by ``score``."""

    def __init__(self, s: KickSettings, feet: set[str], torso_height: float, heading: float = 0.0) -> None:
        self.settings, self.feet = s, feet
        self.lowest = torso_height
        self.sway = 0.0
        self.heading, self.turn = heading, 0.0  # rad: the start's, and the largest turn from it
        self.touch_slot, self.touched_by = 0, ""
        self.touched = False  # a foot met the ball (touch_slot stays 0 if it was not the foot that counts)
        self.measured = True  # the world reports contacts (the league server's text does not: s_b is -1 then)

    def body(self, p: Perception, tilt_counts: bool) -> None:
        self.lowest = min(self.lowest, float(p.torso_pos[2]))
        if tilt_counts:
            self.sway = max(self.sway, math.acos(min(1.0, float(p.torso_rot[2, 2]))))
        if p.torso_rot[2, 2] > 0.5:  # every cycle the torso is within 60 deg of upright (a lying one has no heading)
            turned = yaw_of(p.torso_rot) - self.heading  # a robot turned away cannot see its ball
            self.turn = max(self.turn, abs(math.atan2(math.sin(turned), math.cos(turned))))

    def touch(self, sim, slot: int) -> None:
        """The first contact of a foot with the ball, during ``slot`` (1-based); with
        ``touch_by=kicking_foot`` a first contact of the other foot leaves s_b at 0 (no kick)."""
        if not self.touched and self.measured:
            contacts = sim.ball_contacts()
            if contacts is None:  # the world cannot say (the league server's text): not measured, never "no touch"
                self.measured, self.touch_slot, self.touched_by = False, UNMEASURED, "not measured"
                return
            hit = [b for b in contacts if b in self.feet]
            if hit:
                s = self.settings
                by = str(s.kicking_foot) if s.kicking_foot in hit else hit[0]
                counts = s.touch_by == TouchBy.feet or by == s.kicking_foot
                self.touched, self.touched_by, self.touch_slot = True, by, slot if counts else 0

    @property
    def fell(self) -> bool:
        return self.lowest < self.settings.fall_height

    def stopped(self, p: Perception) -> bool:
        return float(np.linalg.norm(p.ball_vel)) < self.settings.stop_speed

    def rolls_alone(self, sim, p: Perception) -> bool:
        """Touched, ``rollout_distance`` from the torso and touching nothing: the ball may roll on alone."""
        s = self.settings
        return (s.rollout_distance > 0 and self.touched
                and math.dist(p.ball_pos[:2], p.torso_pos[:2]) > s.rollout_distance and not sim.ball_contacts())

    def outcome(self, scene: KickScene, ball_start: np.ndarray, ball: np.ndarray, n_slots: int, fouls: int,
                deepest: float, cycles: int, failed: bool, reward: KickRewardSettings, seen: bool = True) -> KickOutcome:
        """``seen``: the ball's end is known (False: the league server's vision lost it moving)."""
        s = self.settings
        if not seen:
            ball = np.full(3, np.nan)
        d = scene.relative(ball[:2]) - scene.relative(ball_start[:2])
        final = scene.relative(ball[:2])
        trace = KickTrace(float(d[0]), float(d[1]), self.touch_slot, n_slots, (float(final[0]), float(final[1])),
                          scene.target, self.fell, fouls, max(deepest, NO_BOXES_MET), self.sway, self.turn)
        fitness, value = score(trace, s, reward)
        if not self.measured and reward.gated:  # eq. 6.3 without s_b: no number, rather than a wrong one
            fitness, value = float("nan"), float("nan")
        L, W = s.field_size
        field_xy = np.asarray(s.robot_position) + ball[:2] - scene.origin  # the start torso is at robot_position
        error = float(math.hypot(final[0] - scene.target[0], final[1] - scene.target[1])) if scene.target else float("nan")
        if failed or not math.isfinite(fitness) or not seen:
            fitness, value = float("nan"), float("nan")
        return KickOutcome(fitness, value, trace.dx, trace.dy, self.touch_slot, trace.fell, trace.fouls, cycles, failed,
                           scene.target, error, bool(abs(field_xy[0]) > L / 2 or abs(field_xy[1]) > W / 2),
                           self.touched_by, trace.deepest, self.sway, seen, self.turn)


def target_grid(box: tuple[float, float, float, float], nx: int, ny: int) -> list[tuple[float, float]]:
    """Targets at the centres of an nx x ny grid of cells over ``box`` (x_min, x_max, y_min, y_max)."""
    x0, x1, y0, y1 = box
    xs = [x0 + (x1 - x0) * (i + 0.5) / nx for i in range(nx)]
    ys = [y0 + (y1 - y0) * (j + 0.5) / ny for j in range(ny)]
    return [(x, y) for x in xs for y in ys]


class KickEpisode:
    """The kick scene's episode, as a ``NaoEnv`` task: the one definition that a slot behaviour's
    trials (``KickTask``), a policy's (the PPO path) and the Gymnasium ids play.

    The scene is placed at each reset (``KickScene.place``: ball noise, a target drawn in
    ``target_box`` unless ``reset(options={"target": (x, y)})`` fixes it) and what a kick is,
    ``KickWatch``'s. Observation terms (after the base environment's): the head height h (m); the
    ball relative to the torso, in the torso's heading frame (x forward, y left, z up; m); with
    ``targeted``, the target relative to the torso and relative to the ball in the same frame (m).

    A slot behaviour's episode (``reset(options={"motion": Motion})``) settles first: the stance
    held ``settle_time`` seconds with the ball in place (``settling``); then, counted from the
    behaviour's start, it ends once the behaviour is over and the ball has stopped (or, never
    touched, half a second after it), or, ``fall_watch`` after the behaviour, when the touched ball
    may roll on alone (it is rolled out: the same physics without the robot), or ``timeout`` after
    the behaviour began; the tilt counts until ``fall_watch`` after the behaviour, and the first
    touch is credited to the slot active then (``acting``). A policy's episode ends (terminated)
    when the robot falls, when the touched ball has stopped or, ``fall_watch`` after the touch, may
    roll on alone, or when the ball is still untouched ``touch_time`` seconds in; the environment
    truncates it at ``timeout``.

    Reward (``reward``): the outcome's fitness (eq. 6.3, 6.4 or minus eq. 7.2, less the task's
    ``penalties``: falls, fouls, near fouls, sway; ``score``) once, on the episode's last step
    whatever ends it: an untouched ball scores its distance from the target, never more than a
    kick toward it. Shaping terms of ours with weight > 0 every cycle: the kicking foot
    approaching the ball (m closer this cycle) and the ball moving toward the target (targeted)
    or forward (m this cycle). ``info`` carries each term as ``reward_<name>``, summing to the
    reward; ``outcome`` is the last finished episode's ``KickOutcome``.
    """

    def __init__(self, settings: KickSettings, reward: KickRewardSettings | None = None) -> None:
        self.settings = settings
        self._given = None if reward is None else check_reward(settings, reward)
        self.reward_settings = self._given or self._default(None)
        self.scene: KickScene | None = None
        self.env: NaoEnv | None = None
        big = 40.0
        self.observation_terms = [
            Term("head_height", [0.0], [1.0], lambda p: np.array([p.head_pos[2]])),
            Term("ball", [-big, -big, -1.0], [big, big, 2.0], self._ball),
        ]
        if settings.targeted:
            self.observation_terms += [Term("target", [-big, -big], [big, big], self._target),
                                       Term("target_from_ball", [-big, -big], [big, big], self._target_from_ball)]
        self._motion: Motion | None = None
        self._settle = 0
        self._slot, self._motion_over, self._over_at = 0, True, None
        self._done = False
        self._k = 0
        self._touched_at = 0
        self._ball_start = np.zeros(3)
        self._foot_ball = self._ball_goal = 0.0
        self.watch: KickWatch | None = None
        self.outcome: KickOutcome | None = None

    def _default(self, motion) -> KickRewardSettings:
        """The reward when none is given: eq. 6.3 for a slot behaviour, eq. 6.4 (or 7.2) for a
        policy, which has no slots to gate on."""
        if motion is not None:
            return KickRewardSettings()
        return KickRewardSettings(KickReward.target_distance if self.settings.targeted else KickReward.kick_sparse)

    def _to_torso(self, p: Perception, xy: np.ndarray) -> np.ndarray:
        return to_frame(xy, p.torso_pos, yaw_of(p.torso_rot))

    def _ball(self, p: Perception) -> np.ndarray:
        if p.ball_pos is None:
            return np.zeros(3)
        return np.append(self._to_torso(p, p.ball_pos), p.ball_pos[2] - p.torso_pos[2])

    def _target_world(self) -> np.ndarray | None:
        if self.scene is None or self.scene.target is None:
            return None
        return np.array(self.scene.world(self.scene.target))

    def _target(self, p: Perception) -> np.ndarray:
        t = self._target_world()
        return np.zeros(2) if t is None else self._to_torso(p, t)

    def _target_from_ball(self, p: Perception) -> np.ndarray:
        t = self._target_world()
        if t is None or p.ball_pos is None:
            return np.zeros(2)
        return self._target(p) - self._to_torso(p, p.ball_pos)

    def _foot_to_ball(self, p: Perception) -> float:
        foot = p.box_pos[self.env.sim.box_names.index(self.settings.kicking_foot)]
        return float(np.linalg.norm(p.ball_pos - foot))

    def _ball_progress(self, p: Perception) -> float:
        """How far the ball has gone toward the target (targeted) or forward, from its start (m)."""
        sc = self.scene
        now, start = sc.relative(p.ball_pos[:2]), sc.relative(self._ball_start[:2])
        if sc.target is None:
            return float(now[0] - start[0])
        goal = np.asarray(sc.target, float)
        return float(np.linalg.norm(goal - start) - np.linalg.norm(goal - now))

    @property
    def settling(self) -> bool:
        """A slot behaviour's episode is still settling: its driver holds the stance."""
        return self._settle > 0 and not self._done

    def on_reset(self, env: NaoEnv, perception: Perception) -> None:
        s = self.settings
        target = env.reset_options.get("target")
        if target is not None:
            s = replace(s, target=(float(target[0]), float(target[1])))
        self.env = env
        self._motion = env.reset_options.get("motion")
        self.reward_settings = self._given or self._default(self._motion)
        self.scene = KickScene.place(env, s, env.np_random)
        cycle = env.sim.cycle
        self._settle = round(self.settings.settle_time / cycle) if self._motion is not None else 0
        self._walking = self._motion is not None and s.approach == Approach.walk
        if self._walking:  # the lead-in is the walk to the ball, which its driver ends (kick_begins)
            self._settle = round(s.approach_timeout / cycle)
        self._slot, self._motion_over, self._over_at = 0, self._motion is None, None
        self._limit = round(self.settings.timeout / cycle)
        # a slot behaviour's cycles in which the tilt counts: its slots, then the fall watch
        self._watched = self._motion.cycles + round(self.settings.fall_watch / cycle) if self._motion is not None else 0
        self._done, self._k, self._touched_at, self.outcome = False, 0, 0, None
        self.watch = KickWatch(self.settings, set(env.robot.feet), float(env.sim.last.torso_pos[2]), self.scene.yaw)
        p = env.sim.last
        # where the ball lies when the kick begins: a slot behaviour's once it has settled
        self._ball_start = p.ball_pos.copy() if self._motion is not None else self.scene.ball_start.copy()
        self._foot_ball, self._ball_goal = self._foot_to_ball(p), 0.0
        if env.recording and self.scene.target is not None:
            env.annotate(target_xy=self.scene.world(self.scene.target))

    def acting(self, slot: int, over: bool) -> None:
        """A slot behaviour's player says, before each step, which slot (0-based) is active this
        cycle and whether its slots are over."""
        self._slot, self._motion_over = slot, over

    def reward(self, p: Perception, truncating: bool = False) -> tuple[float, dict[str, float]]:
        if self._settle > 0:
            return self._settling_step(p)
        s, r, watch, env = self.settings, self.reward_settings, self.watch, self.env
        self._k += 1
        cycle = env.sim.cycle
        motion = self._motion
        failed = bool(p.sim_failed)
        ball = None
        if motion is not None:  # a slot behaviour's episode
            watch.body(p, self._k <= self._watched)
            end = failed
            if not failed:
                watch.touch(env.sim, self._slot + 1)  # after the behaviour: S + 1
                if self._motion_over:
                    self._over_at = self._k if self._over_at is None else self._over_at
                    waited = (self._k - self._over_at) * cycle
                    if watch.stopped(p) and (watch.touched or waited >= 0.5) and waited >= 2 * cycle:
                        end = True
                    elif waited >= s.fall_watch and watch.rolls_alone(env.sim, p):
                        ball, rolled = env.roll_ball(s.stop_speed, self._limit - self._k)
                        self._k += rolled
                        end = True
                end = end or self._k >= self._limit  # the episode ends itself at the timeout
        else:  # a policy's
            watch.body(p, True)
            watch.touch(env.sim, 1)
            if watch.touched and not self._touched_at:
                self._touched_at = self._k
            end = failed or watch.fell
            if not end and watch.touched:
                after = (self._k - self._touched_at) * cycle
                if watch.stopped(p) and after >= 2 * cycle:
                    end = True
                elif after >= s.fall_watch and watch.rolls_alone(env.sim, p):
                    ball, _ = env.roll_ball(s.stop_speed, max(1, self._limit - self._k))
                    end = True
            elif not end and self._k * cycle >= s.touch_time:
                end = True
        terms: dict[str, float] = {}
        if r.approach_weight > 0:
            now = self._foot_to_ball(p)
            if not watch.touched:  # the approach counts until the touch
                terms["approach"] = r.approach_weight * (self._foot_ball - now)
            self._foot_ball = now
        if r.progress_weight > 0:
            now = self._ball_progress(p)
            terms["progress"] = r.progress_weight * (now - self._ball_goal)
            self._ball_goal = now
        self._done = end  # truncating, the environment ends the episode: the reward is paid all the same
        if end or truncating:
            # a rolled-out ball is known; else the world's last sight of it, known if its speed is
            # (the server's vision: not if it was lost from view while it moved)
            seen = ball is not None or bool(np.isfinite(p.ball_vel).all())
            terms.update(self._finish(p.ball_pos if ball is None else ball, failed, seen))
        return float(sum(terms.values())), terms

    def kick_gap(self, p: Perception) -> tuple[float, float]:
        """(gap, bearing): how far (m) the ball lies ahead of its kick place (``ball_offset`` from the
        kicking foot), along the torso's heading, and the bearing (rad, left +) the torso should
        walk on to bring the kicking foot there: what a walk-in's driver steers by."""
        foot = self._to_torso(p, p.box_pos[self.env.sim.box_names.index(self.settings.kicking_foot)])
        ball = self._to_torso(p, p.ball_pos)
        gap, side = ball - foot - np.asarray(self.settings.ball_offset, float)
        return float(gap), math.atan2(float(side), max(float(gap), 0.3))  # near the ball: no sharp turn

    def kick_begins(self) -> None:
        """A walk-in's driver: the walk is over, the slots begin (the ball's start is where it lies now)."""
        self._settle = 0
        self._ball_start = self.env.sim.last.ball_pos.copy()

    def _settling_step(self, p: Perception) -> tuple[float, dict[str, float]]:
        """A cycle of a slot behaviour's lead-in: only the torso's lowest height is watched (and, on
        a walk to the ball, a touch: a ball walked into is no kick, s_b = 0)."""
        self._settle -= 1
        self.watch.lowest = min(self.watch.lowest, float(p.torso_pos[2]))
        if self._walking and not p.sim_failed:
            self.watch.touch(self.env.sim, 0)
        if self._walking and self.watch.fell:  # fallen on the way: the episode ends, the ball where it lies
            self._ball_start = self.scene.ball_start.copy()
            self._done = True
            return 0.0, self._finish(p.ball_pos, False)
        if p.sim_failed:
            self._ball_start = p.ball_pos.copy()
            self._done = True
            return 0.0, self._finish(p.ball_pos, True)
        if self._settle == 0:
            self._ball_start = p.ball_pos.copy()
        return 0.0, {}

    def _finish(self, ball: np.ndarray, failed: bool, seen: bool = True) -> dict[str, float]:
        """The outcome (``outcome``) and the terms it pays on the last step."""
        r, s = self.reward_settings, self.settings
        slots = self._motion.slots if self._motion is not None else 1
        self.outcome = self.watch.outcome(self.scene, self._ball_start, ball, slots, self.env.fouls,
                                          self.env.sim.deepest_penetration, self._k, failed, r, seen)
        if failed or not seen:
            return {}
        o = self.outcome
        terms = {r.name.value: r.sense * o.reward}
        charged = penalties(o, s)  # the score's
        for name in ("fall", "fouls", "near_foul", "sway", "turn"):
            if charged[name]:
                terms[name] = charged[name]
        return terms

    def terminated(self, p: Perception) -> bool:
        return self._done


def summarise(outs: list[KickOutcome]) -> dict:
    """The kick's figures over trials (Table 6.1's columns; the grid's error for targeted kicks)."""
    n = len(outs)
    ran = [o for o in outs if not o.sim_failed]
    ok = [o for o in ran if o.ball_seen]  # the distances: the trials whose ball's end is known
    dx = np.array([o.dx for o in ok]) if ok else np.zeros(0)
    dy = np.array([o.dy for o in ok]) if ok else np.zeros(0)
    slots: dict[str, int] = {}
    hitters: dict[str, int] = {}
    deepest = [o.deepest for o in ran if math.isfinite(o.deepest)]  # NaN: a world that reports no contacts
    for o in ran:
        key = str(o.touch_slot)
        slots[key] = slots.get(key, 0) + 1
        hitters[o.touched_by or "none"] = hitters.get(o.touched_by or "none", 0) + 1
    out = {
        "trials": n,
        "distance_mean": float(dx.mean()) if len(dx) else None,
        "distance_best": float(dx.max()) if len(dx) else None,
        "distance_sem": float(dx.std(ddof=1) / math.sqrt(len(dx))) if len(dx) > 1 else 0.0,
        "lateral_mean": float(np.abs(dy).mean()) if len(dy) else None,
        "direction_mean_deg": float(np.degrees(np.arctan2(dy, dx)).mean()) if len(dx) else None,
        "travel_mean": float(np.hypot(dx, dy).mean()) if len(dx) else None,
        "fall_rate": float(np.mean([o.fell for o in ran])) if ran else None,
        "fouls_mean": float(np.mean([o.fouls for o in outs])) if n else 0.0,
        "clean_rate": float(np.mean([o.success for o in outs])) if n else 0.0,
        "touch_slot_counts": dict(sorted(slots.items())),  # s_b -> trials (0: never touched, or not by the foot that counts; -1: not measured)
        "touched_by_counts": dict(sorted(hitters.items())),  # the foot that met the ball first -> trials
        # how close the trials came to a foul (the 2019 rule fouls beyond 4 mm) and to a fall
        "penetration_max_mm": round(1000 * max(deepest), 2) if deepest else None,  # None: not measured (the league's server)
        "sway_mean_deg": float(np.degrees(np.mean([o.sway for o in ran]))) if ran else None,
        "turn_mean_deg": float(np.degrees(np.mean([o.turn for o in ran]))) if ran else None,  # the torso's largest turn
        "sim_failed": n - len(ran),
        "ball_unseen": len(ran) - len(ok),  # the league server's vision lost the moving ball (a fallen robot's): no distance
    }
    errors = np.array([o.error for o in ok if o.target is not None])
    if len(errors):
        out.update(error_mean=float(errors.mean()), error_median=float(np.median(errors)))
    return out


def describe(f: dict) -> str:
    """One log line of a kick's figures (``summarise``'s)."""
    if f.get("distance_mean") is None:
        if f.get("ball_unseen"):  # they ran; the robot's vision lost every ball (a robot that falls cannot see it)
            return (f"no distance: the ball not seen to its end in {f['ball_unseen']} of {f['trials']} trials (the "
                    f"robot's vision lost it), falls {100 * f['fall_rate']:.0f}%, largest turn {f['turn_mean_deg']:.0f} deg")
        return f"no trial finished ({f['trials']} trials)"
    deepest = (f"deepest {f['penetration_max_mm']:.1f} mm" if f["penetration_max_mm"] is not None
               else "self-penetration not measured")
    touch = (f"first touch in slot {f['touch_slot_counts']}" if set(f["touch_slot_counts"]) != {str(UNMEASURED)}
             else "first touch not measured (the league's server reports no contacts)")
    line = (f"distance {f['distance_mean']:.2f} m (best {f['distance_best']:.2f}, SEM {f['distance_sem']:.2f}), "
            f"lateral {f['lateral_mean']:.2f} m, direction {f['direction_mean_deg']:+.1f} deg, falls {100 * f['fall_rate']:.0f}%, "
            f"fouls {f['fouls_mean']:.2f} per trial ({deepest}), mean largest tilt "
            f"{f['sway_mean_deg']:.0f} deg, turn {f['turn_mean_deg']:.0f} deg, {touch} over {f['trials']} trials")
    if f.get("ball_unseen"):
        line += f"; the ball not seen to its end in {f['ball_unseen']} trials (no distance: the robot's vision lost it)"
    if "error_mean" in f:
        line += f"; target error mean {f['error_mean']:.2f} m, median {f['error_median']:.2f} m"
    return line


def plot_distribution(out: Path, outcomes: list[KickOutcome], title: str) -> Path | None:
    """An evaluation's distribution: the kick's distance and direction, and where the balls stopped."""
    ok = [o for o in outcomes if not o.sim_failed and o.ball_seen]  # a ball lost from view has no distance to draw
    if not ok:
        return None
    plt = pyplot()
    dx = np.array([o.dx for o in ok])
    dy = np.array([o.dy for o in ok])
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(13, 4))
    a.hist(dx, bins=30, color="tab:orange")
    a.set_xlabel("distance dx (m)")
    a.set_ylabel("trials")
    b.hist(np.degrees(np.arctan2(dy, dx)), bins=30, color="tab:purple")
    b.set_xlabel("direction (deg, left positive)")
    fell = np.array([o.fell for o in ok], bool)
    c.scatter(dx[~fell], dy[~fell], s=6, label="stood")
    c.scatter(dx[fell], dy[fell], s=6, color="tab:red", label="fell")
    c.set_xlabel("dx (m)")
    c.set_ylabel("dy (m)")
    c.set_aspect("equal", adjustable="datalim")
    c.legend(fontsize=8)
    fig.suptitle(f"{title}: {len(ok)} trials, mean {dx.mean():.2f} m" if len(dx) else title, fontsize=10)
    return save(fig, Path(out))


def check(settings: KickSettings, reward, robot, neural: bool = False) -> None:
    if reward is not None:  # None: the episode's default for the path
        check_reward(settings, reward, neural)
    if neural and settings.approach == Approach.walk:
        raise ValueError("task.approach=walk is a slot kick's (a gait walks to the ball, the slots kick); a policy "
                         "stands behind it (task.approach=stand)")
    if settings.approach == Approach.walk:
        path = project_path(settings.approach_gait)
        if not path.is_file():
            raise ValueError(f"task.approach_gait={settings.approach_gait}: no such file")
        xml_io.load_gait(path)  # a bad file is its own one line
    check_placement(robot, settings)


def failed() -> KickOutcome:
    nan = math.nan
    return KickOutcome(nan, nan, nan, nan, 0, False, 0, 0, True)


_TABLE = (Figure("distance_mean", "distance (m)", 1.0, "{:.2f}"),
          Figure("fall_rate", "falls (%)", 100.0, "{:.1f}", higher_is_better=False))
_COMMON = dict(settings=KickSettings, reward=KickRewardSettings, headline="distance_mean", slot_task=KickTask,
               env_task=KickEpisode, check=check, failed=failed, summarise=summarise, describe=describe,
               plot=plot_distribution, success_first=False)
KICK = TaskKind(name="kick", title="kick", table=_TABLE, score_label="distance (m)", **_COMMON)
TARGETED = TaskKind(name="targeted_kick", title="targeted kick",
                    table=_TABLE + (Figure("error_mean", "target error (m)", 1.0, "{:.2f}", higher_is_better=False),),
                    score_label="target error (m)", **_COMMON)
