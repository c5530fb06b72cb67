"""The league server, emulated over a physics backend.

``Simulator`` owns one backend world and adds what the server does around its physics:
the one-cycle command delay and speed clamp, frozen joints of the self-collision rule,
start poses (built once, then restored from a snapshot), beam noise, sensors in league
units (degrees, deg/s, m/s^2, torso frame with x right / y forward / z up as the server
reports GYR and ACC), optional Gaussian sensor noise, and blow-up detection. Each cycle returns
the new ``Perception``; recorders are the environment's (``NaoEnv.hooks``), not the simulator's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from nao_lab.robot import facts as F
from nao_lab.robot.kinematics import axis_angle, lowest_point
from nao_lab.robot.model import RobotModel
from nao_lab.sim.actuation import CommandDelay, TargetTracker
from nao_lab.sim.backend import NOMINAL, Physics, PhysicsBackend, RawState, StartState
from nao_lab.sim.poses import (READY_CALM_CYCLES, READY_CALM_GYRO, READY_MAX_CYCLES, READY_TOLERANCE, StartPose,
                               named_joint_angles, start_pose)

from nao_lab.sim.referee import Foul, RefereeSettings, SelfCollisionReferee
from nao_lab.settings import CONF, at_least, above, check_bounds, defaults_from, within

_DEG = 180.0 / math.pi
_RAD = math.pi / 180.0
_TO_RSG = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # URDF (x fwd, y left) -> rsg (x right, y fwd)


# the world's noise: each trial's physics perturbed (``Physics``, drawn by ``draw_physics``), so that a
# search cannot lean on one engine's exact masses, motors and contacts (issue 28); a std of the log of
# each factor, and noise_delay a probability
PHYSICS_RANGES = {"noise_mass": (0.0, 1.0), "noise_torque": (0.0, 1.0), "noise_friction": (0.0, 2.0),
                  "noise_softness": (0.0, 2.0), "noise_delay": (0.0, 1.0)}  # key -> its range, wherever it is set
PHYSICS_KEYS = tuple(PHYSICS_RANGES)


def physics_noise(key: str):
    """The field of the world's noise ``key`` (ServerSettings', and evaluate's that replaces it)."""
    return within(CONF, *PHYSICS_RANGES[key])
NOISE_KEYS = ("beam_noise_xy", "beam_noise_angle", "noise_joint", "noise_gyro", "noise_acc", "noise_frp",
              "noise_command", *PHYSICS_KEYS)  # ServerSettings' noise, each >= 0


@dataclass(frozen=True)
@defaults_from("server/league")
class ServerSettings:
    """League-server behaviour around the physics: the ``server`` group's schema, defaults from
    ``conf/server/league.yaml`` (which documents each)."""

    action_delay: int = within(CONF, 0, 1000)  # cycles between sending a command and its effect (the server's: 1)
    beam_noise_xy: float = at_least(CONF)  # m, std of the start position noise
    beam_noise_angle: float = at_least(CONF)  # deg, std of the start heading noise
    noise_joint: float = at_least(CONF)  # deg, std of joint-angle noise
    noise_gyro: float = at_least(CONF)  # deg/s
    noise_acc: float = at_least(CONF)  # m/s^2
    noise_frp: float = at_least(CONF)  # N
    noise_command: float = at_least(CONF)  # rad/s, std of noise on every realised speed command (the agent's imprecision)
    blowup_speed: float = above(CONF)  # m/s; a body faster than this ends the episode as sim_failed
    noise_mass: float = physics_noise("noise_mass")  # std of log(each body's mass factor): 0.05, about +-5%
    noise_torque: float = physics_noise("noise_torque")  # std of log(each motor's torque factor)
    noise_friction: float = physics_noise("noise_friction")  # std of log(the robot-ground grip factor), one a trial
    noise_softness: float = physics_noise("noise_softness")  # std of log(the robot-ground softness factor), one a trial
    noise_delay: float = physics_noise("noise_delay")  # probability that a trial's commands act one cycle later still

    def __post_init__(self) -> None:
        check_bounds(self, "server")  # finite first: a NaN is no noise level

    @property
    def perturbs_physics(self) -> bool:
        return any(getattr(self, k) > 0 for k in PHYSICS_KEYS)


def draw_physics(s: ServerSettings, rng: np.random.Generator, n_bodies: int, n_joints: int) -> tuple[Physics, int]:
    """A trial's world (``Physics``) and its extra command delay in cycles, from the world's noise
    of ``s``: log-normal factors (never negative, 1 the median), drawn mass, torque, friction,
    softness, delay, each only where its noise is on (so the other noises' draws stay as they were)."""
    def factor(std: float, n: int | None = None):
        if std <= 0:
            return None if n else 1.0
        return np.exp(rng.normal(0.0, std, n)) if n else float(np.exp(rng.normal(0.0, std)))

    physics = Physics(mass=factor(s.noise_mass, n_bodies), torque=factor(s.noise_torque, n_joints),
                      friction=factor(s.noise_friction), softness=factor(s.noise_softness))
    return physics, int(s.noise_delay > 0 and rng.random() < s.noise_delay)


def sensor_noise(s: ServerSettings, rng: np.random.Generator, q: np.ndarray, gyro: np.ndarray,
                 acc: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The server settings' Gaussian noise on the joint angles, the gyro and the accelerometer,
    drawn in that order (a league robot's simulator draws the same)."""
    if s.noise_joint > 0:
        q = q + rng.normal(0.0, s.noise_joint, q.shape)
    if s.noise_gyro > 0:
        gyro = gyro + rng.normal(0.0, s.noise_gyro, 3)
    if s.noise_acc > 0:
        acc = acc + rng.normal(0.0, s.noise_acc, 3)
    return q, gyro, acc


@dataclass
class Perception:
    """What the robot senses in one cycle (league units), plus the ground truth tasks need."""

    time: float  # s since reset
    q: np.ndarray  # joint angles, deg, model joint order
    qd: np.ndarray  # joint speeds, deg/s
    gyro: np.ndarray  # deg/s, torso frame (x right, y forward, z up)
    acc: np.ndarray  # m/s^2, torso frame, ~(0, 0, +9.81) at rest
    head_pos: np.ndarray  # m, world (x forward, y left, z up); head_pos[2] is the get-up's h
    torso_pos: np.ndarray
    torso_quat: np.ndarray  # x, y, z, w
    ball_pos: np.ndarray | None
    frozen: np.ndarray  # bool per joint: held by the self-collision rule
    fouls: list[Foul] = field(default_factory=list)  # fouls that began this cycle
    sim_failed: bool = False
    raw: RawState | None = None  # the backend's state, SI units (valid until the next step)
    _frp: Callable[[], dict] | dict | None = None

    # What the raw state holds that tasks read, in the world frame (valid until the next step).
    @property
    def torso_rot(self) -> np.ndarray:
        """(3, 3) torso -> world rotation (x forward, y left, z up)."""
        return self.raw.torso_rot

    @property
    def ball_vel(self) -> np.ndarray | None:
        return self.raw.ball_vel

    @property
    def box_pos(self) -> np.ndarray:
        """(n_boxes, 3) centres of the collider boxes, ``Simulator.box_names`` order."""
        return self.raw.box_pos

    @property
    def box_rot(self) -> np.ndarray:
        return self.raw.box_rot

    def touching(self) -> bool:
        """Does any body part touch the ground (a query: ask only when needed)?"""
        return self.raw.touching()

    @property
    def frp(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Foot force sensors: foot -> (point m, force N) in the foot frame (x right, y forward),
        only for feet touching the ground. Read on demand (contacts cost a query)."""
        if callable(self._frp):
            self._frp = self._frp()
        return self._frp or {}


class Simulator:
    """One emulated league server with one robot (and optionally a ball)."""

    def __init__(self, robot: RobotModel, backend: PhysicsBackend, referee: RefereeSettings,
                 server: ServerSettings) -> None:
        self.robot, self.backend, self.server = robot, backend, server
        self.cycle = backend.cycle
        self.box_names = backend.box_names
        self.referee = SelfCollisionReferee(robot, backend.box_names, referee)
        self.max_speed = np.array([j.max_speed for j in robot.joints])
        self.delay = CommandDelay(len(robot.joints), server.action_delay)
        self.tracker = TargetTracker(self.max_speed, self.cycle)
        self._min_speed = -self.max_speed
        self._frozen = np.zeros(len(robot.joints), bool)
        self._hold = np.zeros(len(robot.joints))
        self._was_frozen = np.zeros(len(robot.joints), bool)
        self._snapshots: dict[str, int] = {}
        self._perturbed = False  # the backend's physics other than as built (a trial of the world's noise)
        self.time, self._cycles = 0.0, 0
        self._prev_vel = np.zeros(3)
        self._gravity = np.array([0.0, 0.0, F.GRAVITY])
        self.last: Perception | None = None

    # -- episodes ----------------------------------------------------------------------------
    def reset(self, pose: str, rng: np.random.Generator | None = None) -> Perception:
        """Restore start pose ``pose`` (built and snapshotted on first use), with beam noise from ``rng``."""
        if pose not in self._snapshots:
            self._set_physics(NOMINAL, 0)  # every start is built in the world as made
            self._build(start_pose(pose))
            self._snapshots[pose] = self.backend.save()
        self.backend.restore(self._snapshots[pose])
        s = self.server
        if rng is not None and (s.beam_noise_xy > 0 or s.beam_noise_angle > 0):
            dx, dy = rng.normal(0.0, s.beam_noise_xy, 2) if s.beam_noise_xy > 0 else (0.0, 0.0)
            yaw = math.radians(rng.normal(0.0, s.beam_noise_angle)) if s.beam_noise_angle > 0 else 0.0
            self.backend.shift(dx, dy, yaw)
        if rng is not None and s.perturbs_physics:
            self._set_physics(*draw_physics(s, rng, len(self.robot.bodies), len(self.robot.joints)))
        else:
            self._set_physics(NOMINAL, 0)
        self.delay.reset()
        return self._begin(rng)

    def _set_physics(self, physics: Physics, extra_delay: int) -> None:
        """This episode's world: ``physics`` in the backend, commands ``extra_delay`` cycles later still."""
        if self._perturbed or not physics.nominal:
            self.backend.perturb(physics)
            self._perturbed = not physics.nominal
        if self.delay.delay != self.server.action_delay + extra_delay:
            self.delay = CommandDelay(len(self.robot.joints), self.server.action_delay + extra_delay)

    def start_from(self, start: StartState, realised: np.ndarray | None = None,
                   in_flight: np.ndarray | None = None) -> Perception:
        """Begin an episode from an arbitrary state (a recorded one, say): the robot at ``start``
        at rest, the motors running ``realised`` and ``in_flight`` the command sent last cycle."""
        self.backend.place(start)
        self._set_physics(NOMINAL, 0)
        self.delay.reset()
        if realised is not None:
            self.delay.current = np.asarray(realised, float)
        if in_flight is not None and self.delay.delay >= 1:
            self.delay._queue[-1] = np.asarray(in_flight, float)
        return self._begin(None)

    def _begin(self, rng: np.random.Generator | None) -> Perception:
        """The clock, the referee and the sensors start afresh from the world as it is now."""
        self.referee.reset()
        self._was_frozen[:] = False
        self._frozen = np.zeros(len(self.robot.joints), bool)
        self.time, self._cycles = 0.0, 0
        raw = self.backend.state()
        self._prev_vel = raw.torso_lin_vel.copy()
        self.last = self._perceive(raw, [], rng)
        return self.last

    # -- the ball -----------------------------------------------------------------------
    def place_ball(self, pos: tuple[float, float, float] | None,
                   vel: tuple[float, float, float] | None = None) -> Perception:
        """Put the ball at ``pos`` (None: out of play), at rest or moving at ``vel`` (no spin),
        between cycles; senses again."""
        self.backend.place_ball(pos, vel)
        return self.refresh()

    @property
    def ball_radius(self) -> float:
        """m: the league's ball (the 2019 rules')."""
        return F.BALL_RADIUS

    def ball_contacts(self) -> tuple[str, ...]:
        """Names of the robot's bodies touching the ball now."""
        return self.backend.ball_contacts()

    def roll_ball(self, stop_speed: float, max_cycles: int,
                  each: Callable[[np.ndarray, np.ndarray], None] | None = None) -> tuple[np.ndarray, int]:
        """The ball, out of the robot's reach, rolled on alone (``PhysicsBackend.roll_ball``);
        ``each(pos, vel)`` after every rolled cycle, if given."""
        return self.backend.roll_ball(stop_speed, max_cycles, each)

    @property
    def standing_head_height(self) -> float:
        """m: the head height standing that a get-up is judged against (``task.standing_height: null``)."""
        return F.STANDING_HEAD_HEIGHT

    @property
    def in_flight_deg(self) -> np.ndarray:
        """Degrees each joint will still move under the commands sent but not yet realised."""
        return self.delay.in_flight * self.cycle * _DEG

    @property
    def deepest_penetration(self) -> float:
        """m: this episode's deepest self-penetration beyond the pairs' resting overlap."""
        return float(self.referee.deepest)

    def refresh(self) -> Perception:
        """Sense again without stepping, after the world was changed between cycles (a ball placed)."""
        self.last = self._perceive(self.backend.state(), [], None)
        return self.last

    def _build(self, pose: StartPose) -> None:
        """Place the robot for ``pose`` and let it settle (a real fall for the fall poses)."""
        q = named_joint_angles(self.robot, pose.joints)
        rot = axis_angle(np.array([0.0, 1.0, 0.0]), pose.pitch)
        z = -lowest_point(self.robot, q, rot) + pose.drop
        w = math.cos(pose.pitch / 2)
        self.backend.place(StartState((0.0, 0.0, z), (0.0, math.sin(pose.pitch / 2), 0.0, w), tuple(q)))
        self.delay.reset()
        self._begin(None)
        target = named_joint_angles(self.robot, pose.settle_joints or pose.joints)
        steps = round(pose.settle_time / self.cycle)
        limit = round(max(pose.max_time, pose.settle_time) / self.cycle)
        still = 0
        for k in range(limit):
            p = self.step_targets(target)
            moving = np.linalg.norm(p.raw.torso_lin_vel) > 0.02 or np.linalg.norm(p.raw.torso_ang_vel) > 0.1
            still = 0 if moving else still + 1
            if k + 1 >= steps and (not pose.until_still or still >= 5):
                break
        if pose.ready_joints:
            self._get_ready(named_joint_angles(self.robot, pose.ready_joints))
        # The snapshot starts with the motors at rest, so every episode begins the same way.
        self.backend.set_joint_speeds(np.zeros(len(self.robot.joints)))

    def _get_ready(self, target: np.ndarray) -> None:
        """FC Portugal's Get_Up state 0: ``target`` until reached (each joint within
        READY_TOLERANCE, nothing in flight), then the gyro calm for READY_CALM_CYCLES cycles."""
        calm = 0
        for _ in range(READY_MAX_CYCLES):
            p = self.last
            reached = (np.abs(p.q - target * _DEG).max() < READY_TOLERANCE
                       and np.abs(self.delay.in_flight * self.cycle * _DEG).max() < READY_TOLERANCE)
            calm = calm + 1 if reached and np.abs(p.gyro).max() < READY_CALM_GYRO else 0
            if calm >= READY_CALM_CYCLES:
                return
            self.step_targets(target)

    # -- cycles ------------------------------------------------------------------------------
    def step(self, speeds: np.ndarray | None, rng: np.random.Generator | None = None) -> Perception:
        """Send one speed command (rad/s, model order; None = keep the last) and run one cycle."""
        realised = self.delay.push(speeds)
        if rng is not None and self.server.noise_command > 0:
            realised = realised + rng.normal(0.0, self.server.noise_command, realised.shape)
        applied = np.minimum(np.maximum(realised, self._min_speed), self.max_speed)
        frozen = self._frozen
        if frozen.any():
            # The server commands speed 0 and ODE's exact solver holds it; pybullet's iterative
            # solver lets a loaded speed-0 motor creep (degrees per second), so a frozen joint
            # is held at the angle it had when it froze.
            q = self.last.raw.q
            newly = frozen & ~self._was_frozen
            self._hold[newly] = q[newly]
            hold = np.clip((self._hold - q) / self.cycle, -self.max_speed, self.max_speed)
            applied = np.where(frozen, hold, applied)
        self._was_frozen = frozen
        self.backend.set_joint_speeds(applied)
        self.backend.step_cycle()
        self._cycles += 1
        self.time = self._cycles * self.cycle  # a counter, so 10 s is 10.0 and not 9.99999
        raw = self.backend.state()
        fouls = self.referee.judge(self.time, raw.box_pos, raw.box_rot)
        self._frozen = self.referee.frozen(self.time)
        p = self._perceive(raw, fouls, rng)
        self.last = p
        return p

    def step_targets(self, target: np.ndarray, rng: np.random.Generator | None = None) -> Perception:
        """One cycle towards target angles (rad) through the agent-side ``TargetTracker``, which
        sees the joint angles as perceived (with their noise, if any), as an agent does."""
        q = self.last.q * _RAD if self.last is not None else self.backend.state().q
        return self.step(self.tracker(target, q, self.delay.in_flight), rng)

    # -- sensing -----------------------------------------------------------------------------
    def _perceive(self, raw: RawState, fouls: list[Foul], rng: np.random.Generator | None) -> Perception:
        to_torso = _TO_RSG @ raw.torso_rot.T
        accel = (raw.torso_lin_vel - self._prev_vel) / self.cycle + self._gravity
        self._prev_vel = raw.torso_lin_vel
        q = raw.q * _DEG
        qd = raw.qd * _DEG
        gyro = to_torso @ raw.torso_ang_vel * _DEG
        acc = to_torso @ accel
        cycle_now = self._cycles

        def frp():
            if self._cycles != cycle_now or self.backend is None:
                raise RuntimeError("foot forces are read on demand: read Perception.frp before the next step")
            return {name: (_TO_RSG @ pt, _TO_RSG @ f) for name, (pt, f) in raw.foot_contacts.items()}

        s = self.server
        if rng is not None:
            q, gyro, acc = sensor_noise(s, rng, q, gyro, acc)
            if s.noise_frp > 0:  # drawn now, so the random stream does not depend on who reads what
                frp = {k: (pt, f + rng.normal(0.0, s.noise_frp, 3)) for k, (pt, f) in frp().items()}
        # NaN anywhere in the state reaches the fastest-body speed (and NaN <= x is False);
        # the sum catches a backend that reports NaN angles without velocities.
        failed = not (raw.max_link_speed <= s.blowup_speed and math.isfinite(raw.q.sum()))
        return Perception(
            time=self.time, q=q, qd=qd, gyro=gyro, acc=acc, _frp=frp, head_pos=raw.head_pos,
            torso_pos=raw.torso_pos, torso_quat=raw.torso_quat, ball_pos=raw.ball_pos,
            frozen=self._frozen, fouls=fouls, sim_failed=bool(failed), raw=raw,
        )

    def close(self) -> None:
        self.backend.close()

