"""The NAO world in MuJoCo: the same ``RobotModel`` as MJCF built in code (``mujoco.MjSpec``).

Choices (fidelity_notes.md, "MuJoCo"; measured against the server's traces by ``make fidelity``):
- The model: each body framed at the anchor of the hinge that carries it, as the URDF; colliders
  only where the server has them; no self-contact (robot geoms contype 1 / conaffinity 0, the
  plane 0 / 1, the ball 1 / 1); angles in radians (MjSpec's default is degrees).
- Motors as ODE's hinge motor: per hinge a ``frictionloss`` row of the joint's 10 N*m whose
  reference acceleration is set, between ``mj_step1`` and ``mj_step2``, so that the joint reaches
  the commanded speed within the step if the torque allows (MuJoCo's ``velocity`` actuator
  chatters once its force saturates); the rows are made hard (impedance 0.9999), as ODE's are.
  Islands are disabled, so the rows keep that reference.
- Contacts (``contacts``): ``ode`` solves the server's own contact law on MuJoCo's rows: between
  ``mj_step1`` and ``mj_step2`` each contact row gets ODE's equations (dWorldStep: J v' = c - CFM f),
  i.e. regulariser R = CFM / h and reference (c - J v) / h, with the pair's soft ERP and CFM, its
  force-dependent slip as the friction rows' CFM, the 1 mm surface layer, the ball's bounce, and a
  cone wide enough to stand for ODE's unlimited mu. ``soft`` keeps MuJoCo's own soft contacts,
  Coulomb ``friction`` standing in for the slip law.
- The step: one 0.02 s step a cycle, as the server's one dWorldStep. ODE's ERP is a fraction
  corrected per step, so the same ERP at a finer step is a stiffer contact; at 0.005 s the
  server's get-ups stood less often (FC Portugal's front get-ups 0-50%, not 70-100%).
- State: after the last step the body poses are brought to the integrated state (kinematics and
  centre-of-mass velocities); contacts and their forces are those of the step just solved.
- Drag: the server's -0.01 v, -0.01 omega on every body (``bodies``) or summed on the torso
  (``lumped``), from the cycle's start velocities, as external forces held over the substeps.
- Snapshots: qpos, qvel, act, the solver's warm start and time, copied.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar
from enum import StrEnum

import mujoco
import numpy as np

from nao_lab.robot import facts as F
from nao_lab.robot.model import Body, RobotModel
from nao_lab.settings import CONF, above, at_least, coerce_fields, defaults_from, fraction, within
from nao_lab.sim._mujoco_kernels import body_drag, body_velocities, fastest, ode_rows
from nao_lab.sim.backend import Drag, Physics, RawState, StartState, substeps


class Contacts(StrEnum):
    """The contact law of a MuJoCo world."""

    ode = "ode"  # the server's ODE contact equations, solved on MuJoCo's constraint rows
    soft = "soft"  # MuJoCo's soft contacts with Coulomb friction (``friction``)


_GROUND = F.mix_surfaces(F.SURFACE_ROBOT, F.SURFACE_FIELD)  # the server's robot-ground pair: (ERP, CFM, slip)


@dataclass(frozen=True)
@defaults_from("sim/mujoco")
class MujocoSettings:
    """Physics knobs of one MuJoCo world: the ``sim`` group's schema for ``sim=mujoco``."""

    engine: str = CONF  # the backend (nao_lab.sim.engines)
    cycle: float = F.CYCLE  # s, the league's agent cycle
    time_step: float = F.CYCLE  # s per physics step (the server: one 0.02 s step a cycle); must divide the cycle
    solver_iterations: int = within(CONF, 1, 100_000)  # the constraint solver's iterations per step
    friction: float = at_least(CONF)  # Coulomb mu of robot and ball on the ground with contacts=soft (the server's is unlimited)
    drag: Drag = CONF  # the server's drag: bodies | lumped | off
    contacts: Contacts = CONF  # the contact law: ode (the server's) | soft (MuJoCo's own)
    # the ball-robot contact with contacts=ode, fitted to the server's shots at the foot
    # (experiments/kick/fit_contact.py; conf/sim/mujoco.yaml says what it gives)
    ball_robot_erp: float = fraction(CONF)  # share of the penetration corrected per step
    ball_robot_cfm: float = above(CONF)  # constraint force mixing of the normal row (softness)
    ball_robot_slip: float = above(CONF)  # force-dependent slip of the friction rows
    ball_robot_bounce: float = fraction(CONF)  # restitution above the ball's minimum bounce speed (0.8 m/s)
    # the robot-ground contact with contacts=ode: the server's mix of the two surfaces (a knob for
    # measuring how much an outcome hangs on it: experiments/kick/long_kick_replay.py --scan)
    ground_robot_erp: float = fraction(CONF)  # share of a body's penetration into the ground corrected per step (0.4)
    ground_robot_cfm: float = above(CONF)  # softness of the normal row (1e-4)
    ground_robot_slip: float = above(CONF)  # force-dependent slip of the friction rows, m/(N*s) (5e-3)

    # what a behaviour file records of the world it was made in (nao_lab.replay), beside sim.engine
    RECORDED: ClassVar[tuple[str, ...]] = ("ball_robot_erp", "ball_robot_cfm", "ball_robot_slip", "ball_robot_bounce",
                                           "ground_robot_erp", "ground_robot_cfm", "ground_robot_slip")
    # what a trial's world noise can perturb here (Physics; the delay is the emulated server's)
    PERTURBS: ClassVar[tuple[str, ...]] = ("noise_mass", "noise_torque", "noise_friction", "noise_softness", "noise_delay")
    # what artefacts made before these settings existed were made with: the server's mix of the
    # two surfaces (ERP (0.5 + 0.6) / 2, CFM (0.05 + 1e-4) / 2, slip (0.6 + 5e-3) / 2, the ball's bounce),
    # and the robot-ground pair the server's mix as today
    BEFORE: ClassVar[dict[str, float]] = {"ball_robot_erp": 0.55, "ball_robot_cfm": 0.02505, "ball_robot_slip": 0.3025,
                                          "ball_robot_bounce": 0.8,
                                          **dict(zip(("ground_robot_erp", "ground_robot_cfm", "ground_robot_slip"), _GROUND))}

    def __post_init__(self) -> None:
        coerce_fields(self, "sim")
        if self.engine != "mujoco":
            raise ValueError(f"sim.engine={self.engine!r}: these are MuJoCo's settings")
        self.substeps  # noqa: B018  (validates the time step now)

    @property
    def substeps(self) -> int:
        return substeps(self.cycle, self.time_step)


_PARKED = (100.0, 100.0, F.BALL_RADIUS)  # the ball out of play
_ODE_MU = 100.0  # the friction cone with contacts=ode: wide enough never to bind, as ODE's infinite mu
_FIELD, _ROBOT, _BALL = 0, 1, 2  # surfaces (facts.SURFACE_*)
_ROLL_SURFACES = np.array([_FIELD, _BALL])  # the roll-out world's geoms: the ground, the ball
_ELLIPTIC = int(mujoco.mjtConstraint.mjCNSTR_CONTACT_ELLIPTIC)


def _pair_table(settings: MujocoSettings) -> np.ndarray:
    """(surface, surface) -> (ERP, CFM, slip, bounce, minimum bounce speed) of their contacts: the
    server's mix of the two surfaces, the ball-robot and robot-ground pairs as ``settings`` set them."""
    surfaces = (F.SURFACE_FIELD, F.SURFACE_ROBOT, F.SURFACE_BALL)
    table = np.zeros((3, 3, 5))
    for a in range(3):
        for b in range(3):
            ball = _BALL in (a, b)  # only the ball's surface enables bounce: ODE then takes its values
            table[a, b] = (*F.mix_surfaces(surfaces[a], surfaces[b]),
                           F.BALL_BOUNCE if ball else 0.0, F.BALL_MIN_BOUNCE_SPEED if ball else math.inf)
    s = settings
    table[_ROBOT, _BALL] = table[_BALL, _ROBOT] = (s.ball_robot_erp, s.ball_robot_cfm, s.ball_robot_slip,
                                                   s.ball_robot_bounce, F.BALL_MIN_BOUNCE_SPEED)
    table[_ROBOT, _FIELD, :3] = table[_FIELD, _ROBOT, :3] = (s.ground_robot_erp, s.ground_robot_cfm,
                                                             s.ground_robot_slip)
    return table
  # (w x r)_i = w[a_i] r[b_i] - w[b_i] r[a_i]


def _mu(settings: MujocoSettings) -> float:
    return _ODE_MU if settings.contacts == Contacts.ode else settings.friction


def _spec(settings: MujocoSettings) -> mujoco.MjSpec:
    s = mujoco.MjSpec()
    s.compiler.degree = False
    o = s.option
    o.timestep, o.gravity, o.iterations = settings.time_step, [0.0, 0.0, -F.GRAVITY], settings.solver_iterations
    o.cone, o.integrator = mujoco.mjtCone.mjCONE_ELLIPTIC, mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    o.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ISLAND)  # islands would rebuild the rows' references
    plane = s.worldbody.add_geom()
    plane.type, plane.size, plane.name = mujoco.mjtGeom.mjGEOM_PLANE, [200.0, 200.0, 0.1], "ground"
    plane.contype, plane.conaffinity, plane.friction = 0, 1, [_mu(settings), 0.0, 0.0]
    return s


def _add_ball(s: mujoco.MjSpec, settings: MujocoSettings) -> None:
    ball = s.worldbody.add_body()
    ball.name, ball.pos = "ball", list(_PARKED)
    ball.add_freejoint().name = "ball"
    g = ball.add_geom()
    g.name, g.type, g.size = "ball", mujoco.mjtGeom.mjGEOM_SPHERE, [F.BALL_RADIUS, 0.0, 0.0]
    g.mass, g.contype, g.conaffinity, g.friction = F.BALL_MASS, 1, 1, [_mu(settings), 0.0, 0.0]


def _add_body(parent, b: Body, pos, frame, friction: float):
    body = parent.add_body()
    body.name, body.pos = b.name, list(pos)
    off = [c - f for c, f in zip(b.centre, frame)]
    body.ipos, body.mass, body.inertia, body.explicitinertial = off, b.mass, list(b.inertia), True
    if b.collider:
        g = body.add_geom()
        g.name, g.pos, g.mass, g.density = b.name, off, 0.0, 0.0  # the body's inertia is the server's, as given
        if b.shape == "box":
            g.type, g.size = mujoco.mjtGeom.mjGEOM_BOX, [x / 2 for x in b.size]
        elif b.shape == "sphere":
            g.type, g.size = mujoco.mjtGeom.mjGEOM_SPHERE, [b.size[0], 0.0, 0.0]
        else:
            g.type, g.size = mujoco.mjtGeom.mjGEOM_CAPSULE, [b.size[0], b.size[1] / 2, 0.0]
        g.contype, g.conaffinity, g.friction = 1, 0, [friction, 0.0, 0.0]
    return body


def build_model(robot: RobotModel, settings: MujocoSettings, ball: bool) -> mujoco.MjModel:
    """The MJCF of ``robot`` (and the ground, and the ball), compiled."""
    s = _spec(settings)
    frame = {robot.bodies[0].name: (0.0, 0.0, 0.0)}
    for j in robot.joints:
        frame[j.child] = j.anchor
    root = robot.bodies[0]
    bodies = {root.name: _add_body(s.worldbody, root, (0.0, 0.0, 1.0), frame[root.name], _mu(settings))}
    bodies[root.name].add_freejoint().name = "root"
    for j in robot.joints:
        pos = [a - p for a, p in zip(j.anchor, frame[j.parent])]
        child = _add_body(bodies[j.parent], robot.body[j.child], pos, frame[j.child], _mu(settings))
        hinge = child.add_joint()
        hinge.name, hinge.type, hinge.axis = j.name, mujoco.mjtJoint.mjJNT_HINGE, list(j.axis)
        hinge.range, hinge.limited = [j.lower, j.upper], mujoco.mjtLimited.mjLIMITED_TRUE
        hinge.frictionloss = j.max_torque  # the motor's torque (see set_joint_speeds)
        # a hard row: MuJoCo's default impedance (0.9-0.95) lets a loaded motor give way (a robot
        # holding Zero_Bent_Knees sank to the ground in 1 s); ODE's motor row is rigid
        hinge.solimp_friction = [0.9999, 0.9999, 0.001, 0.5, 2.0]
        hinge.solref_friction = [2 * settings.time_step, 1.0]
        bodies[j.child] = child
    if ball:
        _add_ball(s, settings)
    return s.compile()


_XYZW = np.array([1, 2, 3, 0])  # MuJoCo's quaternions are w, x, y, z


def _ball_drag(d: mujoco.MjData, body: int, dof: int) -> None:
    """The server's drag on the ball (body ``body``, free joint from dof ``dof``) as an external force."""
    v = d.qvel[dof:dof + 6]  # world linear, body-frame angular velocity
    d.xfrc_applied[body, :3] = -F.BALL_DRAG_LINEAR * v[:3]
    d.xfrc_applied[body, 3:] = -F.BALL_DRAG_ANGULAR * (d.xmat[body].reshape(3, 3) @ v[3:])


class MujocoBackend:
    """One MuJoCo world holding ground, the NAO and (optionally) the ball."""

    def __init__(self, robot: RobotModel, settings: MujocoSettings, ball: bool = False) -> None:
        self.robot, self.settings = robot, settings
        self.cycle, self._substeps = settings.cycle, settings.substeps
        m = self.model = build_model(robot, settings, ball)
        self.data = mujoco.MjData(m)
        self._qadr = np.array([m.jnt_qposadr[m.joint(j.name).id] for j in robot.joints])
        self._dadr = np.array([m.jnt_dofadr[m.joint(j.name).id] for j in robot.joints])
        self._bodies = np.array([m.body(b.name).id for b in robot.bodies])
        self._torso = m.body(robot.bodies[0].name).id
        self._head = m.body("head").id
        self.box_names = tuple(b.name for b in robot.bodies if b.collider and b.shape == "box")
        self._boxes = np.array([m.geom(n).id for n in self.box_names])
        self._robot_geom = {m.geom(b.name).id: b.name for b in robot.bodies if b.collider}
        self._is_robot_geom = np.zeros(m.ngeom, bool)  # the same set as a mask: touching() in one array test
        self._is_robot_geom[list(self._robot_geom)] = True
        self._feet = {name: m.body(name).id for name in robot.feet}
        self._ground = m.geom("ground").id
        self._ball = m.body("ball").id if ball else None
        self._ball_geom = m.geom("ball").id if ball else None
        self._ball_q = m.jnt_qposadr[m.joint("ball").id] if ball else None
        self._ball_v = m.jnt_dofadr[m.joint("ball").id] if ball else None
        self._target = np.zeros(m.nv)  # commanded speed per dof (the hinges'; 0 for free joints)
        # MuJoCo lays the constraint rows out equality first, then dof friction in dof order: with no
        # equality constraint and every hinge a friction row, the motors are rows 0..J-1, always
        self._motor_dofs = np.sort(self._dadr)
        self._motor_rows = np.arange(len(self._dadr))
        self._motor_target = np.zeros(len(self._dadr))
        surface = np.full(m.ngeom, _ROBOT)
        surface[self._ground] = _FIELD
        if ball:
            surface[self._ball_geom] = _BALL
        self._surface, self._pairs = surface, _pair_table(settings)
        # the world as built, which a trial's Physics multiplies (perturb)
        self._built = (m.body_mass[self._bodies].copy(), m.body_inertia[self._bodies].copy(),
                       m.dof_frictionloss[self._dadr].copy(), self._pairs.copy(), m.geom_friction[:, 0].copy(),
                       m.geom_solref[:, 0].copy())
        self._ode = settings.contacts == Contacts.ode
        self._snapshots: dict[int, tuple] = {}
        self._state: RawState | None = None
        self._vel: tuple[np.ndarray, np.ndarray] | None = None
        self._lin, self._ang = np.zeros((len(self._bodies), 3)), np.zeros((len(self._bodies), 3))  # reused
        self._roll: tuple | None = None
        mujoco.mj_forward(m, self.data)

    # -- placing ---------------------------------------------------------------------------
    def place(self, start: StartState) -> None:
        d = self.data
        d.qpos[0:3] = start.torso_pos
        x, y, z, w = start.torso_quat
        d.qpos[3:7] = (w, x, y, z)
        d.qpos[self._qadr] = start.q
        d.qvel[:6] = 0.0
        d.qvel[self._dadr] = 0.0
        self._target[:] = 0.0
        self._motor_target = np.zeros(len(self._dadr))
        self._settle()

    def shift(self, dx: float, dy: float, yaw: float) -> None:
        d = self.data
        d.qpos[0] += dx
        d.qpos[1] += dy
        turn = np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
        out = np.zeros(4)
        mujoco.mju_mulQuat(out, turn, d.qpos[3:7].copy())
        d.qpos[3:7] = out
        self._settle()

    def place_ball(self, pos, vel=None) -> None:
        if self._ball is None:
            raise ValueError("this world has no ball: build it with ball=True")
        d, a, v = self.data, self._ball_q, self._ball_v
        d.qpos[a:a + 3] = pos if pos is not None else _PARKED
        d.qpos[a + 3:a + 7] = (1.0, 0.0, 0.0, 0.0)
        d.qvel[v:v + 6] = 0.0
        if vel is not None:
            d.qvel[v:v + 3] = vel
        self._settle()

    def _settle(self) -> None:
        mujoco.mj_forward(self.model, self.data)
        self._state = self._vel = None

    def save(self) -> int:
        d = self.data
        handle = len(self._snapshots)
        self._snapshots[handle] = (d.qpos.copy(), d.qvel.copy(), d.act.copy(), d.qacc_warmstart.copy(), d.time,
                                   self._target.copy())
        return handle

    def restore(self, handle: int) -> None:
        d = self.data
        qpos, qvel, act, warm, time, target = self._snapshots[handle]
        d.qpos[:], d.qvel[:], d.act[:], d.qacc_warmstart[:], d.time = qpos, qvel, act, warm, time
        self._target[:] = target
        self._motor_target = target[self._motor_dofs]
        d.xfrc_applied[:] = 0.0
        self._settle()

    def perturb(self, physics: Physics) -> None:
        """The world's masses, motor torques (the hinge rows' force bound) and robot-ground contact
        as multiples of the built ones. With contacts=ode the grip is the server's slip law, so
        ``friction`` divides the slip (the cone is unlimited, as ODE's) and ``softness`` multiplies
        the CFM; with contacts=soft they multiply Coulomb mu and the contacts' time constant."""
        m, p = self.model, physics
        mass, inertia, torque, pairs, mu, solref = self._built
        m.body_mass[self._bodies] = mass * (1.0 if p.mass is None else p.mass)
        m.body_inertia[self._bodies] = inertia * (1.0 if p.mass is None else p.mass[:, None])
        m.dof_frictionloss[self._dadr] = torque * (1.0 if p.torque is None else p.torque)
        self._pairs[:] = pairs
        for a, b in ((_ROBOT, _FIELD), (_FIELD, _ROBOT)):
            self._pairs[a, b, 1] = pairs[a, b, 1] * p.softness
            self._pairs[a, b, 2] = pairs[a, b, 2] / p.friction
        robot = self._is_robot_geom
        m.geom_friction[robot, 0] = mu[robot] * (1.0 if self._ode else p.friction)
        m.geom_solref[robot, 0] = solref[robot] * (1.0 if self._ode else p.softness)
        self._settle()

    # -- stepping --------------------------------------------------------------------------
    def set_joint_speeds(self, speeds: np.ndarray) -> None:
        """Target speeds for the coming cycle, reached with at most each joint's torque (the
        friction rows' force bound) as ODE's hinge motor reaches them."""
        self._target[self._dadr] = speeds
        self._motor_target = self._target[self._motor_dofs]

    def step_cycle(self) -> None:
        m, d = self.model, self.data
        self._apply_drag()
        inv_dt = 1.0 / m.opt.timestep
        rows, dofs, target = self._motor_rows, self._motor_dofs, self._motor_target
        for _ in range(self._substeps):
            mujoco.mj_step1(m, d)
            d.efc_aref[rows] = (target - d.qvel[dofs]) * inv_dt
            if self._ode:
                self._ode_contacts(inv_dt)
            mujoco.mj_step2(m, d)
        # mj_step2 integrates after computing the step's kinematics: bring the body poses and
        # velocities to the integrated state (what ``state`` reads); the contacts and their
        # forces stay those of the step just solved, as the server's perceptors report them
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_comVel(m, d)
        self._state = self._vel = None

    def _ode_contacts(self, inv_dt: float, d: mujoco.MjData | None = None, first: int | None = None,
                      surface: np.ndarray | None = None) -> None:
        """ODE's contact rows (dxJointContact, dWorldStep) on MuJoCo's (``_mujoco_kernels.ode_rows``):
        this world's, or the roll-out world's (``d``, its first contact row, its geoms' surfaces)."""
        if d is None:
            d, first, surface = self.data, len(self._motor_rows), self._surface
        ode_rows(d.nefc, first, d.efc_type, d.efc_id, d.efc_vel, d.efc_pos, d.efc_aref, d.efc_R,
                 d.efc_D, d.contact.geom, d.contact.friction, d.contact.mu, surface, self._pairs,
                 F.CONTACT_SURFACE_LAYER, inv_dt, _ELLIPTIC)

    def _velocities(self) -> tuple[np.ndarray, np.ndarray]:
        """World linear velocity at each robot body's centre of mass, and angular velocity, of
        the state now: computed once per state (drag and ``state`` both read them)."""
        if self._vel is None:
            d = self.data
            lin, ang = self._lin, self._ang
            body_velocities(d.cvel, d.xipos, d.subtree_com[self._torso], self._bodies, lin, ang)
            self._vel = (lin, ang)
        return self._vel

    def _apply_drag(self) -> None:
        d = self.data
        d.xfrc_applied[:] = 0.0
        if self.settings.drag == Drag.off:
            return
        lin, ang = self._velocities()
        kl, ka = F.BODY_DRAG_LINEAR, F.BODY_DRAG_ANGULAR
        if self.settings.drag == Drag.bodies:
            body_drag(d.xfrc_applied, self._bodies, lin, ang, kl, ka)
        else:
            n = len(self._bodies)
            d.xfrc_applied[self._torso, :3] = -kl * n * lin[0]
            d.xfrc_applied[self._torso, 3:] = -ka * n * ang[0]
        if self._ball is not None:
            _ball_drag(d, self._ball, self._ball_v)

    def roll_ball(self, stop_speed: float, max_cycles: int, each=None) -> tuple[np.ndarray, int]:
        """The ball alone in a world of the ground and the ball, from its state now, until slower
        than ``stop_speed`` or ``max_cycles``: (final position, cycles rolled)."""
        if self._ball is None:
            raise ValueError("this world has no ball: build it with ball=True")
        if self._roll is None:
            s = _spec(self.settings)
            _add_ball(s, self.settings)
            model = s.compile()
            self._roll = (model, mujoco.MjData(model))
        model, data = self._roll
        mujoco.mj_resetData(model, data)  # no warm start or time from the last roll: a roll depends on this ball only
        a, v = self._ball_q, self._ball_v
        data.qpos[:7] = self.data.qpos[a:a + 7]
        data.qvel[:6] = self.data.qvel[v:v + 6]
        k, inv_dt = 0, 1.0 / model.opt.timestep
        for k in range(1, max_cycles + 1):
            _ball_drag(data, 1, 0)
            for _ in range(self._substeps):  # the same contact law as this world's
                mujoco.mj_step1(model, data)
                if self._ode:
                    self._ode_contacts(inv_dt, data, 0, _ROLL_SURFACES)
                mujoco.mj_step2(model, data)
            if each is not None:
                each(data.qpos[:3].copy(), data.qvel[:3].copy())
            if np.linalg.norm(data.qvel[:3]) < stop_speed:
                break
        return data.qpos[:3].copy(), k

    # -- reading ---------------------------------------------------------------------------
    def ball_contacts(self) -> tuple[str, ...]:
        if self._ball is None:
            return ()
        d, names = self.data, set()
        for c in d.contact[:d.ncon]:
            pair = (c.geom1, c.geom2) if c.geom1 == self._ball_geom else (c.geom2, c.geom1)
            if pair[0] == self._ball_geom and pair[1] in self._robot_geom:
                names.add(self._robot_geom[pair[1]])
        return tuple(sorted(names))

    def state(self) -> RawState:
        if self._state is not None:
            return self._state
        d = self.data
        lin, _ = self._velocities()
        rot = d.xmat[self._torso].reshape(3, 3).copy()
        torso_ang = rot @ d.qvel[3:6]  # the free joint's angular velocity is in the body frame
        ball_pos = ball_vel = None
        if self._ball is not None:
            ball_pos = d.qpos[self._ball_q:self._ball_q + 3].copy()
            ball_vel = d.qvel[self._ball_v:self._ball_v + 3].copy()
        self._state = RawState(
            # (indexing with an array copies already)
            q=d.qpos[self._qadr], qd=d.qvel[self._dadr], torso_pos=d.xpos[self._torso].copy(),
            torso_quat=d.xquat[self._torso][_XYZW], torso_rot=rot, torso_lin_vel=d.qvel[0:3].copy(),
            torso_ang_vel=torso_ang, box_pos=d.geom_xpos[self._boxes],
            box_rot=d.geom_xmat[self._boxes].reshape(-1, 3, 3), head_pos=d.xipos[self._head].copy(),
            ball_pos=ball_pos, ball_vel=ball_vel,
            max_link_speed=fastest(lin),
            contacts=self._contact_reading, touching=self._touching,
        )
        return self._state

    def _ground_contacts(self):
        d = self.data
        out = []
        for i, c in enumerate(d.contact[:d.ncon]):
            if self._ground in (c.geom1, c.geom2):
                other = c.geom2 if c.geom1 == self._ground else c.geom1
                if other in self._robot_geom:
                    out.append((i, c, self.model.geom_bodyid[other]))
        return out

    def _touching(self) -> bool:
        """Any robot geom on the ground: ``_ground_contacts`` without a Python loop over every contact
        (a lying robot has dozens, and a task asks each cycle)."""
        d = self.data
        if d.ncon == 0:
            return False
        g = d.contact.geom
        ground = g == self._ground
        other = np.where(ground[:, 0], g[:, 1], g[:, 0])
        return bool((ground.any(axis=1) & self._is_robot_geom[other]).any())

    def _contact_reading(self) -> tuple[dict[str, tuple[np.ndarray, np.ndarray]], float]:
        """(foot -> (point, force) in the foot frame, lowest contact z) from the contacts now."""
        m, d = self.model, self.data
        contacts = self._ground_contacts()
        feet = {}
        wrench = np.zeros(6)
        for name, body in self._feet.items():
            mine = [(i, c) for i, c, b in contacts if b == body]
            if not mine:
                continue
            forces, points, total = [], [], np.zeros(3)
            for i, c in mine:
                mujoco.mj_contactForce(m, d, i, wrench)
                frame = c.frame.reshape(3, 3)  # rows: the contact's normal, then its two tangents
                f_world = frame.T @ wrench[:3]  # on geom2, along the normal from geom1 to geom2
                if c.geom2 == self._ground:
                    f_world = -f_world  # the foot is geom1: the force on it is the opposite
                total += f_world
                forces.append(max(float(wrench[0]), 0.0))
                points.append(c.pos.copy())
            w = np.array(forces)
            w = w / w.sum() if w.sum() > 0 else np.full(len(points), 1.0 / len(points))
            point = (np.array(points) * w[:, None]).sum(0)
            rot = d.xmat[body].reshape(3, 3)
            feet[name] = (rot.T @ (point - d.xipos[body]), rot.T @ total)
        # a contact's point is midway between the surfaces: the robot's deepest point is half the depth below
        min_z = min((float(c.pos[2] + c.dist / 2) for _, c, _ in contacts), default=0.0)
        return feet, min_z

    def close(self) -> None:
        self._snapshots.clear()
