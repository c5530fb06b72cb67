"""The NAO world in pybullet (DIRECT mode, one client per world).

Choices, each measured (README "Physics choices" and ``make bench`` / ``make fidelity``):
- Motors: VELOCITY_CONTROL with the commanded speed and the joint's 10 N*m, as ODE's
  hinge motor. pybullet computes a motor's impulse cap from the *outer* time step, so
  with ``numSubSteps`` the cap would be substeps x 10 N*m; we pass torque / substeps
  (``tests/sim`` checks the resulting acceleration).
- Substeps: pybullet's internal ``numSubSteps`` with one ``stepSimulation`` per cycle, so
  the Python cost is per cycle, not per substep; external forces persist across substeps.
- No self-collision (the server's robot space disables inner collisions): the URDF is
  loaded without URDF_USE_SELF_COLLISION.
- Drag: the server adds -0.01 v and -0.01 omega to every body each step; we apply the same
  law as external forces computed once per cycle (``drag=True``), or leave it out.
- pybullet's default link damping (0.04) is switched off: the server has none.
- Contacts: Coulomb friction ``lateral_friction``; optional soft contacts; optional
  emulation of the server's force-dependent slip (a viscous grip per contact point,
  ``grip`` N*s/m, capped for explicit stability), see fidelity_notes.md.
"""

from __future__ import annotations

import math

import os
import tempfile
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from nao_lab.sim._quiet import quiet_stdout

with quiet_stdout():  # pybullet's C banner, buffered since import, is flushed into /dev/null
    import pybullet as pb

from nao_lab.robot import facts as F  # noqa: E402
from nao_lab.robot.kinematics import ChainKernel  # noqa: E402
from nao_lab.robot.model import RobotModel  # noqa: E402
from nao_lab.sim.backend import Drag, Physics, RawState, StartState, substeps  # noqa: E402
from nao_lab.settings import CONF, above, at_least, coerce_fields, defaults_from, fraction, within
from nao_lab.sim.urdf import robot_urdf  # noqa: E402

# The server's ball bounces (0.8) off the ground and off the robot alike, and nothing else bounces:
# ODE takes the restitution of whichever surface enables it. Bullet multiplies the two bodies'
# restitutions, so the ball carries 0.8 x this scale, the ground 1 / scale and the robot
# ball_robot_bounce / 0.8 / scale: ball-ground 0.8, ball-robot ball_robot_bounce, robot-ground
# below 1e-4 (nothing). Before (ground and robot 0) the ball never bounced at all.
_BOUNCE_SCALE = 100.0


@dataclass(frozen=True)
@defaults_from("sim/pybullet")
class PybulletSettings:
    """Physics knobs of one pybullet world: the ``sim`` group's schema. The defaults are the
    faithful preset's (``conf/sim/pybullet.yaml``, which documents each)."""

    engine: str = CONF  # the backend (nao_lab.sim.engines)
    cycle: float = F.CYCLE
    time_step: float = CONF
    solver_iterations: int = within(CONF, 1, 100_000)
    lateral_friction: float = at_least(CONF)
    spinning_friction: float = at_least(CONF)
    rolling_friction: float = at_least(CONF)
    contact_stiffness: float = at_least(CONF)  # 0: rigid contacts (pybullet's ERP-based default)
    contact_damping: float = at_least(CONF)
    contact_erp: float = fraction(CONF)
    drag: Drag = CONF
    grip: float = at_least(CONF)  # N*s/m per contact point; 0 disables the slip-law emulation
    grip_cap: float = above(CONF)  # grip force at most grip_cap * link mass * |v| / cycle (explicit stability)
    hold_gain: float = fraction(CONF)  # 0: plain velocity motors; > 0: creep-free velocity motors (see set_joint_speeds)
    hold_window: float = at_least(CONF)  # rad the creep-free motor's reference may run ahead of a stalled joint
    ball_rolling_friction: float = at_least(CONF)  # rolling resistance of the ball
    ball_robot_bounce: float = fraction(CONF)  # restitution between ball and robot (the ground's is the fact sheet's)

    # what a behaviour file records of the world it was made in (nao_lab.replay), beside sim.engine
    RECORDED: ClassVar[tuple[str, ...]] = ("ball_robot_bounce",)
    # what a trial's world noise can perturb here (Physics; the delay is the emulated server's): Bullet's
    # rigid contacts have no softness to scale
    PERTURBS: ClassVar[tuple[str, ...]] = ("noise_mass", "noise_torque", "noise_friction", "noise_delay")

    def __post_init__(self) -> None:
        coerce_fields(self, "sim")
        if self.engine != "pybullet":
            raise ValueError(f"sim.engine={self.engine!r}: these are pybullet's settings")
        self.substeps  # noqa: B018  (validates the time step now, not in a worker later)

    @property
    def substeps(self) -> int:
        return substeps(self.cycle, self.time_step)


_URDF_CACHE: dict[int, str] = {}


def _urdf_file(robot: RobotModel) -> str:
    """Write the robot's URDF once per process and type (pybullet loads from files only)."""
    path = _URDF_CACHE.get(robot.type_id)
    if path is None or not os.path.exists(path):
        fd, path = tempfile.mkstemp(prefix=f"nao{robot.type_id}_", suffix=".urdf")
        with os.fdopen(fd, "w") as fh:
            fh.write(robot_urdf(robot))
        _URDF_CACHE[robot.type_id] = path
    return path


class PybulletBackend:
    """One pybullet world holding ground, the NAO and (optionally) the ball."""

    # Out of play, the ball rests on the ground far away: below the plane, Bullet's contact
    # would throw it up under the robot (it lifted a standing robot 10 cm).
    _PARKED = (100.0, 100.0, F.BALL_RADIUS)

    def __init__(self, robot: RobotModel, settings: PybulletSettings, ball: bool = False) -> None:
        self.robot, self.settings = robot, settings
        self.cycle = settings.cycle
        self._substeps = settings.substeps
        c = self._client = self._new_world()
        self._plane = pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c), physicsClientId=c)
        self._robot = pb.loadURDF(_urdf_file(robot), [0, 0, 1], flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        n = pb.getNumJoints(self._robot, physicsClientId=c)
        link_of = {pb.getJointInfo(self._robot, i, physicsClientId=c)[12].decode(): i for i in range(n)}
        link_of[robot.bodies[0].name] = -1
        self._link_name = {i: name for name, i in link_of.items()}
        joint_of = {pb.getJointInfo(self._robot, i, physicsClientId=c)[1].decode(): i for i in range(n)}
        self._joints = [joint_of[name] for name in robot.joint_names]  # model order -> pybullet index
        self._forces = [j.max_torque / self._substeps for j in robot.joints]  # see module docstring
        # Bullet multiplies the two bodies' friction coefficients (capped at 10) and takes a rolling
        # or spinning coefficient times the other body's friction: the ground carries friction 1
        # and no rolling or spinning friction, so a contact's coefficients are the robot's (or the
        # ball's) settings as they are.
        contact = dict(lateralFriction=settings.lateral_friction, spinningFriction=settings.spinning_friction,
                       rollingFriction=settings.rolling_friction,
                       restitution=settings.ball_robot_bounce / F.BALL_BOUNCE / _BOUNCE_SCALE)
        ground = dict(contact, lateralFriction=1.0, spinningFriction=0.0, rollingFriction=0.0, restitution=1.0 / _BOUNCE_SCALE)
        if settings.contact_stiffness > 0:
            contact.update(contactStiffness=settings.contact_stiffness, contactDamping=settings.contact_damping)
        # Damping and the speed clamp belong to the whole multibody and are set on its base; a
        # link's call that names them changes nothing at all (pybullet rejects it silently), so
        # the links' contact settings go in calls of their own (tested: the links' friction).
        # maxJointVelocity: Bullet clamps joint speeds at 100 rad/s by default; the server does
        # not clamp (its speed limit is on the command), so lift it out of the way.
        pb.changeDynamics(self._robot, -1, linearDamping=0, angularDamping=0, maxJointVelocity=1000.0,
                          physicsClientId=c, **contact)
        for link in range(n):
            pb.changeDynamics(self._robot, link, jointDamping=0, physicsClientId=c, **contact)
        pb.changeDynamics(self._plane, -1, physicsClientId=c, **ground)
        # Default motors: pybullet creates velocity motors with its own force; replace them by ours.
        pb.setJointMotorControlArray(self._robot, self._joints, pb.VELOCITY_CONTROL,
                                     targetVelocities=[0.0] * n, forces=self._forces, physicsClientId=c)
        self.box_names = tuple(b.name for b in robot.bodies if b.collider and b.shape == "box")
        self._chain = ChainKernel(robot, self.box_names + ("head",))
        self._n_boxes = len(self.box_names)
        self._n_bodies = len(robot.bodies)
        self._ball_ang_vel = np.zeros(3)
        self._feet = {name: link_of[name] for name in robot.feet}
        self._all_links = list(range(n))
        self._masses = np.array([pb.getDynamicsInfo(self._robot, i, physicsClientId=c)[0] for i in range(-1, n)])
        # the world as built, which a trial's Physics multiplies (perturb); links in the model's body order
        self._body_links = [link_of[b.name] for b in robot.bodies]
        self._built = (self._masses.copy(), [pb.getDynamicsInfo(self._robot, i, physicsClientId=c)[2] for i in range(-1, n)],
                       list(self._forces), settings.lateral_friction)
        self._state: RawState | None = None
        self._contact_cache = None
        self._hold_gains = [settings.hold_gain] * n
        self._unit_gains = [1.0] * n
        self._reference = np.zeros(n)
        self._ball = self._new_ball(c) if ball else None
        self._ground = ground
        self._roll: tuple[int, int] | None = None  # (client, ball) of the ball-only world, built on first use

    def _new_world(self) -> int:
        """A pybullet client with this preset's gravity, time step, substeps and solver."""
        s = self.settings
        with quiet_stdout():  # flushes pybullet's C banner (buffered since import) into /dev/null
            c = pb.connect(pb.DIRECT)
        pb.setGravity(0, 0, -F.GRAVITY, physicsClientId=c)
        pb.setPhysicsEngineParameter(
            fixedTimeStep=s.cycle, numSubSteps=self._substeps, numSolverIterations=s.solver_iterations,
            contactERP=s.contact_erp, deterministicOverlappingPairs=1,
            restitutionVelocityThreshold=F.BALL_MIN_BOUNCE_SPEED, physicsClientId=c,
        )
        return c

    def _new_ball(self, c: int) -> int:
        shape = pb.createCollisionShape(pb.GEOM_SPHERE, radius=F.BALL_RADIUS, physicsClientId=c)
        ball = pb.createMultiBody(F.BALL_MASS, shape, basePosition=self._PARKED, physicsClientId=c)
        # maxJointVelocity: Bullet caps a multibody's coordinate speeds at 100 rad/s, which for
        # a rolling ball of 4.2 cm is 4.2 m/s: a kick could not send it faster. Lifted.
        pb.changeDynamics(ball, -1, linearDamping=0, angularDamping=0, restitution=F.BALL_BOUNCE * _BOUNCE_SCALE,
                          lateralFriction=self.settings.lateral_friction,
                          rollingFriction=self.settings.ball_rolling_friction, maxJointVelocity=10000.0,
                          physicsClientId=c)
        return ball

    # -- placing ---------------------------------------------------------------------------
    def place(self, start: StartState) -> None:
        c = self._client
        pb.resetBasePositionAndOrientation(self._robot, start.torso_pos, start.torso_quat, physicsClientId=c)
        pb.resetBaseVelocity(self._robot, [0, 0, 0], [0, 0, 0], physicsClientId=c)
        for idx, q in zip(self._joints, start.q):
            pb.resetJointState(self._robot, idx, q, 0.0, physicsClientId=c)
        self._state = None
        self._reference = np.array(start.q, float)
        self.set_joint_speeds(np.zeros(len(self._joints)))

    def shift(self, dx: float, dy: float, yaw: float) -> None:
        c = self._client
        pos, quat = pb.getBasePositionAndOrientation(self._robot, physicsClientId=c)
        turn = pb.getQuaternionFromEuler([0, 0, yaw])
        _, new_quat = pb.multiplyTransforms([0, 0, 0], turn, [0, 0, 0], quat)
        pb.resetBasePositionAndOrientation(self._robot, [pos[0] + dx, pos[1] + dy, pos[2]], new_quat, physicsClientId=c)
        self._state = None

    def place_ball(self, pos, vel=None) -> None:
        if self._ball is None:
            raise ValueError("this world has no ball: build it with ball=True")
        c = self._client
        pb.resetBasePositionAndOrientation(self._ball, pos if pos is not None else self._PARKED, (0, 0, 0, 1), physicsClientId=c)
        pb.resetBaseVelocity(self._ball, list(vel) if vel is not None else [0, 0, 0], [0, 0, 0], physicsClientId=c)
        self._state = None

    def save(self) -> int:
        return pb.saveState(physicsClientId=self._client)

    def restore(self, handle: int) -> None:
        pb.restoreState(stateId=handle, physicsClientId=self._client)
        # restoreState leaves the broadphase's pair cache as the last episode left it; rebuilding
        # the contacts now makes the next step independent of what ran before (same seed, same run).
        pb.performCollisionDetection(physicsClientId=self._client)
        self._state = None
        self._reference = self.state().q.copy()

    # -- stepping --------------------------------------------------------------------------
    def perturb(self, physics: Physics) -> None:
        """The links' masses and inertias, the motors' forces and the robot's Coulomb friction as
        multiples of the built ones (``softness``: Bullet's rigid contacts have none; refused before)."""
        c, p = self._client, physics
        masses, inertias, forces, mu = self._built
        scale = np.ones(len(masses))
        if p.mass is not None:
            scale[[i + 1 for i in self._body_links]] = p.mass
        for i, f in enumerate(scale):
            pb.changeDynamics(self._robot, i - 1, mass=float(masses[i] * f),
                              localInertiaDiagonal=[float(x * f) for x in inertias[i]], lateralFriction=mu * p.friction,
                              physicsClientId=c)
        self._masses = masses * scale
        torque = np.ones(len(forces)) if p.torque is None else p.torque
        self._forces = [f * t for f, t in zip(forces, torque)]
        self._state = self._contact_cache = None

    def set_joint_speeds(self, speeds: np.ndarray) -> None:
        """Motor target speeds for the coming cycle, reached with at most each joint's torque.

        Bullet's iterative solver lets a loaded velocity motor creep (a robot told to hold
        still in the Zero pose slowly tips over; the server's exact ODE step holds it). With
        ``hold_gain`` > 0 each motor also tracks the position its commanded speeds imply,
        inside the solver: target speed v plus hold_gain x (reference - angle) / substep,
        the reference being the integral of v, kept within ``hold_window`` of the joint so a
        stalled joint (against the ground, or torque-limited) does not wind it up. The target
        is the reference at mid-cycle, so the correction averages out within the cycle.
        """
        if self.settings.hold_gain <= 0:
            pb.setJointMotorControlArray(self._robot, self._joints, pb.VELOCITY_CONTROL,  # a list converts faster
                                         targetVelocities=speeds.tolist(), forces=self._forces, physicsClientId=self._client)
            return
        q = self.state().q
        w = self.settings.hold_window
        self._reference = np.minimum(np.maximum(self._reference, q - w), q + w)
        target = self._reference + speeds * (0.5 * self.cycle)
        pb.setJointMotorControlArray(self._robot, self._joints, pb.POSITION_CONTROL, targetPositions=target.tolist(),
                                     targetVelocities=speeds.tolist(), forces=self._forces,
                                     positionGains=self._hold_gains, velocityGains=self._unit_gains,
                                     physicsClientId=self._client)
        self._reference = self._reference + speeds * self.cycle

    def step_cycle(self) -> None:
        if self.settings.drag != "off":
            self._apply_drag()
        if self.settings.grip > 0:
            self._apply_grip()
        pb.stepSimulation(physicsClientId=self._client)
        self._state = None

    def _apply_drag(self) -> None:
        """The server's DragController: -c v and -c omega on every body, from the cycle's start velocities.

        ``drag="bodies"`` applies it to each body as the server does (46 engine calls a cycle);
        ``"lumped"`` puts the drag of all bodies, as if they moved with the torso, on the torso
        (2 calls): the same for the robot moving as a whole, without the tiny damping of limb
        swings (a forearm at 6 rad/s feels 0.06 N*m against its 10 N*m motor).
        """
        c, rid = self._client, self._robot
        st = self.state()
        kl, ka = F.BODY_DRAG_LINEAR, F.BODY_DRAG_ANGULAR
        if self.settings.drag == "bodies":
            pb.applyExternalForce(rid, -1, (-kl * st.torso_lin_vel).tolist(), st.torso_pos.tolist(), pb.WORLD_FRAME, physicsClientId=c)
            pb.applyExternalTorque(rid, -1, (-ka * st.torso_ang_vel).tolist(), pb.WORLD_FRAME, physicsClientId=c)
            links = pb.getLinkStates(rid, self._all_links, computeLinkVelocity=1, physicsClientId=c)
            for link, ls in zip(self._all_links, links):
                pb.applyExternalForce(rid, link, [-kl * v for v in ls[6]], ls[0], pb.WORLD_FRAME, physicsClientId=c)
                pb.applyExternalTorque(rid, link, [-ka * w for w in ls[7]], pb.WORLD_FRAME, physicsClientId=c)
        else:
            n = self._n_bodies
            pb.applyExternalForce(rid, -1, (-kl * n * st.torso_lin_vel).tolist(), st.torso_pos.tolist(), pb.WORLD_FRAME, physicsClientId=c)
            pb.applyExternalTorque(rid, -1, (-ka * n * st.torso_ang_vel).tolist(), pb.WORLD_FRAME, physicsClientId=c)
        if self._ball is not None:
            lin, ang = st.ball_vel, self._ball_ang_vel
            pb.applyExternalForce(self._ball, -1, (-F.BALL_DRAG_LINEAR * lin).tolist(), st.ball_pos.tolist(), pb.WORLD_FRAME, physicsClientId=c)
            pb.applyExternalTorque(self._ball, -1, (-F.BALL_DRAG_ANGULAR * ang).tolist(), pb.WORLD_FRAME, physicsClientId=c)

    def _apply_grip(self) -> None:
        """Viscous tangential grip at each ground contact: the server's slip law, -v_t / slip."""
        c, rid = self._client, self._robot
        st = self.state()
        contacts = self._contacts()
        if not contacts:
            return
        count: dict[int, int] = {}
        for cp in contacts:
            count[cp[3]] = count.get(cp[3], 0) + 1
        vel = {}
        for link in count:
            if link == -1:
                vel[link] = (st.torso_pos, st.torso_lin_vel, st.torso_ang_vel)
            else:
                ls = pb.getLinkState(rid, link, computeLinkVelocity=1, physicsClientId=c)
                vel[link] = (np.array(ls[0]), np.array(ls[6]), np.array(ls[7]))
        for cp in contacts:
            link, point = cp[3], np.asarray(cp[5])
            com, lin, ang = vel[link]
            v = lin + np.cross(ang, point - com)
            v[2] = 0.0  # tangential to the ground plane
            cap = self.settings.grip_cap * self._masses[link + 1] / self.cycle / count[link]
            force = -min(self.settings.grip, cap) * v
            pb.applyExternalForce(rid, link, force.tolist(), point.tolist(), pb.WORLD_FRAME, physicsClientId=c)

    def roll_ball(self, stop_speed: float, max_cycles: int, each=None) -> tuple[np.ndarray, int]:
        """Continue the ball alone, from its state now, until slower than ``stop_speed`` (m/s) or
        ``max_cycles``; returns its final position and the cycles rolled. The robot's world is
        left as it is. For a ball out of the robot's reach, which only the ground and its drag
        still act on: the same engine, settings, contact and drag in a world of the ground and
        the ball (Bullet solves separate islands independently), at a fraction of the cost.
        """
        if self._ball is None:
            raise ValueError("this world has no ball: build it with ball=True")
        c0 = self._client
        if self._roll is None:
            c = self._new_world()
            plane = pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c), physicsClientId=c)
            pb.changeDynamics(plane, -1, physicsClientId=c, **self._ground)
            self._roll = (c, self._new_ball(c))
        c, ball = self._roll
        pos, quat = pb.getBasePositionAndOrientation(self._ball, physicsClientId=c0)
        lin, ang = pb.getBaseVelocity(self._ball, physicsClientId=c0)
        pb.resetBasePositionAndOrientation(ball, pos, quat, physicsClientId=c)
        pb.resetBaseVelocity(ball, lin, ang, physicsClientId=c)
        kl, ka = F.BALL_DRAG_LINEAR, F.BALL_DRAG_ANGULAR
        k = 0
        for k in range(1, max_cycles + 1):
            if self.settings.drag != "off":  # as _apply_drag: from the cycle's start velocities
                pos, _ = pb.getBasePositionAndOrientation(ball, physicsClientId=c)
                pb.applyExternalForce(ball, -1, [-kl * v for v in lin], pos, pb.WORLD_FRAME, physicsClientId=c)
                pb.applyExternalTorque(ball, -1, [-ka * w for w in ang], pb.WORLD_FRAME, physicsClientId=c)
            pb.stepSimulation(physicsClientId=c)
            lin, ang = pb.getBaseVelocity(ball, physicsClientId=c)
            if each is not None:
                each(np.array(pb.getBasePositionAndOrientation(ball, physicsClientId=c)[0]), np.array(lin))
            if math.sqrt(lin[0] ** 2 + lin[1] ** 2 + lin[2] ** 2) < stop_speed:
                break
        return np.array(pb.getBasePositionAndOrientation(ball, physicsClientId=c)[0]), k

    # -- reading ---------------------------------------------------------------------------
    def ball_contacts(self) -> tuple[str, ...]:
        """Names of the robot's bodies touching the ball now (a query: ask only when needed)."""
        if self._ball is None:
            return ()
        cps = pb.getContactPoints(self._ball, self._robot, physicsClientId=self._client)
        return tuple(sorted({self._link_name[cp[4]] for cp in cps}))

    def _contacts(self):
        if self._contact_cache is None:
            self._contact_cache = pb.getContactPoints(self._robot, self._plane, physicsClientId=self._client)
        return self._contact_cache

    def state(self) -> RawState:
        """The world now; cached until the next step, so several readers cost one read.

        Body poses come from the compiled kinematic chain (``ChainKernel``) rather than from
        pybullet's link states: the same numbers (tests/sim compares them) at a fraction of
        the cost. ``box_pos``/``box_rot`` are reused buffers, valid until the next step.
        """
        if self._state is not None:
            return self._state
        c, rid = self._client, self._robot
        self._contact_cache = None
        js = pb.getJointStates(rid, self._joints, physicsClientId=c)
        qqd = np.array([s[:2] for s in js])
        q, qd = qqd[:, 0], qqd[:, 1]
        pos, quat = pb.getBasePositionAndOrientation(rid, physicsClientId=c)
        lin, ang = pb.getBaseVelocity(rid, physicsClientId=c)
        torso = np.array(pos + quat + lin + ang)
        rot = np.array(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
        speed = self._chain(q, qd, torso[:3], rot, torso[7:10], torso[10:])
        chain, n = self._chain, self._n_boxes
        ball_pos = ball_vel = None
        if self._ball is not None:
            ball_pos = np.array(pb.getBasePositionAndOrientation(self._ball, physicsClientId=c)[0])
            bl, ba = pb.getBaseVelocity(self._ball, physicsClientId=c)
            ball_vel, self._ball_ang_vel = np.array(bl), np.array(ba)
        self._state = RawState(
            q=q, qd=qd, torso_pos=torso[:3], torso_quat=torso[3:7], torso_rot=rot,
            torso_lin_vel=torso[7:10], torso_ang_vel=torso[10:],
            box_pos=chain.pos[:n], box_rot=chain.rot[:n], head_pos=chain.pos[n].copy(),
            ball_pos=ball_pos, ball_vel=ball_vel, max_link_speed=speed, contacts=self._contact_reading,
            touching=self._touching,
        )
        return self._state

    def _touching(self) -> bool:
        return bool(self._contacts())

    def _contact_reading(self) -> tuple[dict[str, tuple[np.ndarray, np.ndarray]], float]:
        """(foot -> (point, force) in the foot frame, lowest contact z) from this cycle's contacts."""
        contacts = self._contacts()
        feet = {}
        for name, link in self._feet.items():
            cps = [cp for cp in contacts if cp[3] == link]
            if cps:
                ls = pb.getLinkState(self._robot, link, physicsClientId=self._client)
                feet[name] = self._foot_reading(cps, np.array(ls[0]), ls[1], self._substeps)
        min_z = min((cp[5][2] for cp in contacts), default=0.0)
        return feet, float(min_z)

    @staticmethod
    def _foot_reading(cps, link_pos, link_quat, scale: float) -> tuple[np.ndarray, np.ndarray]:
        """Force-weighted contact point and summed contact force, both in the foot's frame."""
        # pybullet reports contact impulses over the outer step; with substeps, scale to forces.
        forces = np.array([cp[9] for cp in cps]) * scale
        # contactNormalOnB points from the plane (B) to the foot (A): the normal force on the foot.
        f_world = scale * sum(np.array(cp[7]) * cp[9] + np.array(cp[11]) * cp[10] + np.array(cp[13]) * cp[12] for cp in cps)
        pts = np.array([cp[5] for cp in cps])
        w = forces / forces.sum() if forces.sum() > 0 else np.full(len(cps), 1.0 / len(cps))
        p_world = (pts * w[:, None]).sum(0)
        rot = np.array(pb.getMatrixFromQuaternion(link_quat)).reshape(3, 3)
        return rot.T @ (p_world - link_pos), rot.T @ f_world

    def close(self) -> None:
        for c in (self._client, self._roll[0] if getattr(self, "_roll", None) else None):
            if c is not None and pb.isConnected(c):
                pb.disconnect(c)
        self._client, self._roll = None, None

    def __del__(self) -> None:  # worlds are cheap to forget; never leak a client
        try:
            self.close()
        except Exception:
            pass
