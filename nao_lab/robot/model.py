"""The league's NAO as plain data: bodies, hinges, ranges, speed caps, symmetry.

``build_robot(type_id)`` assembles the model of one heterogeneous type (0..4) from
``facts.py`` the way the server's rsg files do (each body placed relative to its parent
in the zero pose), then expresses everything in the URDF frame (x forward, y left, z up,
origin at the torso centre) that the simulator uses.

Joint order everywhere is FC Portugal's (head1, head2, lleg1, rleg1, ..., rarm4, then the
type-4 toes), and a joint's canonical name is its server perceptor name (``llj3``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from nao_lab.robot import facts as F
from nao_lab.settings import CONF, defaults_from

Vec3 = tuple[float, float, float]


def rsg_to_urdf(v: Vec3) -> Vec3:
    """rsg (x right, y forward) -> URDF (x forward, y left): a proper rotation about z."""
    return (v[1], -v[0], v[2])


def _add(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@dataclass(frozen=True)
class Body:
    """One rigid body. ``centre`` is its zero-pose position relative to the torso centre (URDF frame)."""

    name: str
    shape: str  # "box" | "sphere" | "capsule"
    size: Vec3  # box: full extents (URDF x, y, z); sphere: (r, 0, 0); capsule along z: (r, cylinder length, 0)
    mass: float
    centre: Vec3
    collider: bool  # the server gives mass-only spheres (hips, shoulders, elbows, ankles) no collider
    limb: str  # torso | head | larm | rarm | lleg | rleg: what the self-collision rule freezes

    @property
    def inertia(self) -> Vec3:
        """Principal moments about the centre, uniform density, as ODE's setBoxTotal/SphereTotal/CapsuleTotal."""
        m = self.mass
        if self.shape == "box":
            x, y, z = self.size
            return (m / 12 * (y * y + z * z), m / 12 * (x * x + z * z), m / 12 * (x * x + y * y))
        if self.shape == "sphere":
            i = 0.4 * m * self.size[0] ** 2
            return (i, i, i)
        r, length, _ = self.size  # ODE dMassSetCapsule, then scaled to the total mass
        m_cyl, m_caps = math.pi * r * r * length, 4.0 / 3.0 * math.pi * r**3
        ia = m_cyl * (0.25 * r * r + length * length / 12) + m_caps * (0.4 * r * r + 0.375 * r * length + 0.25 * length * length)
        iz = (0.5 * m_cyl + 0.4 * m_caps) * r * r
        scale = m / (m_cyl + m_caps)
        return (ia * scale, ia * scale, iz * scale)


@dataclass(frozen=True)
class Joint:
    """One hinge. A positive angle turns ``child`` right-handedly about ``axis`` relative to ``parent``."""

    name: str  # server perceptor name, e.g. "llj3"
    effector: str  # e.g. "lle3"
    fcp_id: str  # FC Portugal / dissertation id, e.g. "lleg3"
    nao_name: str  # Aldebaran name, e.g. "LHipPitch"
    index: int  # position in FC Portugal's order (its numeric XML id)
    parent: str
    child: str
    anchor: Vec3  # zero pose, relative to the torso centre, URDF frame
    axis: Vec3  # unit, URDF frame
    lower: float  # rad
    upper: float  # rad
    max_speed: float  # rad/s
    max_torque: float  # N*m
    limb: str

    @property
    def range_deg(self) -> tuple[float, float]:
        return (math.degrees(self.lower), math.degrees(self.upper))


@dataclass(frozen=True)
class RobotModel:
    """A NAO of one heterogeneous type, in the zero pose."""

    type_id: int
    bodies: tuple[Body, ...]
    joints: tuple[Joint, ...]  # FC Portugal order
    held_joints: tuple[str, ...] = ("hj1", "hj2")  # head and neck, held by every task
    feet: tuple[str, ...] = field(default=("lfoot", "rfoot"))

    @cached_property
    def body(self) -> dict[str, Body]:
        return {b.name: b for b in self.bodies}

    @cached_property
    def joint(self) -> dict[str, Joint]:
        return {j.name: j for j in self.joints}

    @cached_property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.name for j in self.joints)

    @cached_property
    def controlled_joints(self) -> tuple[str, ...]:
        """The joints a task drives: all but head and neck (20; 22 for type 4, with the toes)."""
        return tuple(n for n in self.joint_names if n not in self.held_joints)

    @cached_property
    def box_half(self) -> dict[str, np.ndarray]:
        """Half extents of the collider boxes (a kick's ball is placed clear of them)."""
        return {b.name: np.asarray(b.size) / 2 for b in self.bodies if b.collider and b.shape == "box"}

    @property
    def ball_radius(self) -> float:
        """m, the ball of this robot's league: rcssserver3d's."""
        return F.BALL_RADIUS

    @property
    def total_mass(self) -> float:
        return sum(b.mass for b in self.bodies)

    @cached_property
    def sole_depth(self) -> float:
        """Distance from the torso centre down to the lowest collider point in the zero pose."""
        lows = [b.centre[2] - b.size[2] / 2 for b in self.bodies if b.collider and b.shape == "box"]
        return -min(lows)

    @property
    def torso_height_zero_pose(self) -> float:
        """Torso centre above flat ground when standing in the zero pose (type 0: 0.385 m)."""
        return self.sole_depth

    @property
    def head_height_zero_pose(self) -> float:
        """Head centre above the ground standing in the zero pose (type 0: 0.54 m)."""
        return self.sole_depth + self.body["head"].centre[2]

    @cached_property
    def mirror(self) -> dict[str, tuple[str, float]]:
        """Left/right mirror of each joint and the sign that maps its angle onto the mirror's.

        Derived from the axes: a reflection through the sagittal plane maps an axis a to
        (-a_x, a_y, -a_z) (axes are pseudo-vectors), so roll and yaw joints flip sign,
        pitch joints keep it; a joint without a partner (head) mirrors onto itself.
        """
        out: dict[str, tuple[str, float]] = {}
        for j in self.joints:
            if j.name[0] in "lr" and j.name[1:] and (other := ("r" if j.name[0] == "l" else "l") + j.name[1:]) in self.joint:
                a, b = np.array(j.axis), np.array(self.joint[other].axis)
                reflected = np.array([-a[0], a[1], -a[2]])
                out[j.name] = (other, float(np.sign(reflected @ b)))
            else:
                ax = j.axis
                out[j.name] = (j.name, -1.0 if abs(ax[1]) < 0.5 else 1.0)
        return out

    def summary(self) -> str:
        lines = [
            f"NAO type {self.type_id}: {len(self.bodies)} bodies, {len(self.joints)} hinges, "
            f"mass {self.total_mass:.4f} kg",
            f"zero pose: torso centre {self.torso_height_zero_pose:.3f} m, head centre {self.head_height_zero_pose:.3f} m",
            f"{'id':>3} {'joint':6} {'fcp id':7} {'name':15} {'min deg':>8} {'max deg':>8} {'max rad/s':>9}  axis (x fwd, y left)",
        ]
        for j in self.joints:
            lo, hi = j.range_deg
            held = " (held)" if j.name in self.held_joints else ""
            lines.append(
                f"{j.index:>3} {j.name:6} {j.fcp_id:7} {j.nao_name:15} {lo:8.1f} {hi:8.1f} {j.max_speed:9.4f}  "
                f"({j.axis[0]:+.3f}, {j.axis[1]:+.3f}, {j.axis[2]:+.3f}){held}"
            )
        return "\n".join(lines)


def _unit(v: Vec3) -> Vec3:
    n = math.sqrt(sum(c * c for c in v))
    return (v[0] / n, v[1] / n, v[2] / n)


def _fcp_id(perceptor: str) -> str:
    if perceptor.startswith("hj"):
        return "head" + perceptor[2:]
    side, kind, num = perceptor[0], perceptor[1], perceptor[3:]
    return f"{side}{'leg' if kind == 'l' else 'arm'}{num}"


@dataclass(frozen=True)
@defaults_from("robot/nao0")
class RobotSettings:
    """The ``robot`` group's schema: which heterogeneous type (``conf/robot/nao<N>.yaml``)."""

    type_id: int = CONF

    def __post_init__(self) -> None:
        if self.type_id not in F.HETERO_TYPES:
            raise ValueError(f"robot.type_id={self.type_id}: the league has types 0..4")

    def build(self) -> "RobotModel":
        return build_robot(self.type_id)


def build_robot(type_id: int = 0) -> RobotModel:
    """The NAO of heterogeneous type ``type_id`` (0..4), positions as the rsg files compute them."""
    if type_id not in F.HETERO_TYPES:
        raise ValueError(f"unknown NAO type {type_id!r}: the league has types 0..4")
    t = F.HETERO_TYPES[type_id]
    bodies: list[tuple[str, str, tuple, float, Vec3, bool, str]] = []  # rsg frame first
    joints: list[tuple[str, str, str, str, str, Vec3, Vec3, tuple[float, float], float, str]] = []

    def body(name, spec, centre, collider, limb):
        if "box" in spec:
            x, y, z = spec["box"]
            shape, size = "box", (y, x, z)  # extents in URDF axes
        elif "sphere" in spec:
            shape, size = "sphere", (spec["sphere"], 0.0, 0.0)
        else:
            shape, size = "capsule", (*spec["capsule"], 0.0)
        bodies.append((name, shape, size, spec["mass"], centre, collider, limb))

    def hinge(name, eff, nao, parent, child, anchor, axis, rng, speed, limb):
        joints.append((name, eff, nao, parent, child, anchor, axis, rng, speed, limb))

    origin = (0.0, 0.0, 0.0)
    body("torso", F.TORSO, origin, True, "torso")
    neck = F.NECK["rel_torso"]
    head = _add(neck, F.HEAD["rel_neck"])
    body("neck", F.NECK, neck, True, "head")
    body("head", F.HEAD, head, True, "head")
    hinge("hj1", "he1", "HeadYaw", "torso", "neck", neck, F.HEAD_JOINTS[0][3], F.HEAD_JOINTS[0][4], F.MAX_JOINT_SPEED, "head")
    hinge("hj2", "he2", "HeadPitch", "neck", "head", _add(head, F.HEAD["hj2_anchor_rel_head"]),
          F.HEAD_JOINTS[1][3], F.HEAD_JOINTS[1][4], F.MAX_JOINT_SPEED, "head")

    for side, lr in (("l", -1.0), ("r", 1.0)):
        arm, leg = side + "arm", side + "leg"
        ranges = lambda spec: spec[3] if side == "l" else spec[4]  # noqa: E731
        # Arm: shoulder -> upper arm -> elbow -> lower arm (naoarm.rsg).
        shoulder = F.SHOULDER_REL_TORSO(lr)
        upper = _add(shoulder, F.UPPER_ARM_REL_SHOULDER(lr))
        ex, ez = F.ELBOW_REL_UPPER_ARM_XZ(lr)
        elbow = _add(upper, (ex, t["elbow_y"], ez))
        lower = _add(elbow, F.LOWER_ARM_REL_ELBOW)
        body(side + "shoulder", F.SHOULDER, shoulder, False, arm)
        body(side + "upperarm", F.UPPER_ARM, upper, True, arm)
        body(side + "elbow", F.ELBOW, elbow, False, arm)
        body(side + "lowerarm", F.LOWER_ARM, lower, True, arm)
        chain = [("aj1", "torso", "shoulder", shoulder), ("aj2", "shoulder", "upperarm", shoulder),
                 ("aj3", "upperarm", "elbow", elbow), ("aj4", "elbow", "lowerarm", elbow)]
        for stem, parent, child, anchor in chain:
            spec = F.ARM_JOINTS[stem]
            parent_name = parent if parent == "torso" else side + parent
            hinge(side + stem, side + spec[0], side.upper() + spec[1], parent_name, side + child, anchor,
                  spec[2](lr), ranges(spec), F.MAX_JOINT_SPEED, arm)
        # Leg: hip1 -> hip2 -> thigh -> shank -> ankle -> foot (-> toe) (naoleg.rsg, naolegtoe.rsg).
        hip = (lr * t["hip1_x"], F.HIP1_REL_TORSO_Y, t["hip1_z"])
        thigh = _add(hip, (0.0, F.THIGH_REL_HIP2_Y, t["thigh_z"]))
        shank = _add(thigh, F.SHANK_REL_THIGH)
        ankle = _add(shank, (0.0, F.ANKLE_REL_SHANK_Y, t["ankle_z"]))
        body(side + "hip1", F.HIP1, hip, False, leg)
        body(side + "hip2", F.HIP2, hip, False, leg)
        body(side + "thigh", F.THIGH, thigh, True, leg)
        body(side + "shank", F.SHANK, shank, True, leg)
        body(side + "ankle", F.ANKLE, ankle, False, leg)
        toe_len = t["toe_length"]
        if toe_len is None:
            body(side + "foot", F.FOOT, _add(ankle, F.FOOT_REL_ANKLE), True, leg)
        else:
            fx, fy, fz = F.FOOT["box"]
            toe_mass = F.FOOT["mass"] * 0.5 * toe_len / fy
            foot = _add(ankle, (0.0, F.FOOT_REL_ANKLE[1] - toe_len / 2, F.FOOT_REL_ANKLE[2]))
            toe = _add(foot, (0.0, fy / 2, -(fz - F.TOE_THICKNESS) / 2))
            body(side + "foot", {"box": (fx, fy - toe_len, fz), "mass": F.FOOT["mass"] - toe_mass}, foot, True, leg)
            body(side + "toe", {"box": (fx, toe_len, F.TOE_THICKNESS), "mass": toe_mass}, toe, True, leg)
        knee = _add(shank, F.KNEE_ANCHOR_REL_SHANK)
        chain = [("lj1", "torso", "hip1", hip), ("lj2", "hip1", "hip2", hip), ("lj3", "hip2", "thigh", hip),
                 ("lj4", "thigh", "shank", knee), ("lj5", "shank", "ankle", ankle),
                 ("lj6", "ankle", "foot", _add(ankle, F.ANKLE_ROLL_ANCHOR_REL_ANKLE))]
        if toe_len is not None:
            chain.append(("lj7", "foot", "toe", _add(toe, (0.0, -toe_len / 2, -F.TOE_THICKNESS / 2))))
        for stem, parent, child, anchor in chain:
            spec = F.LEG_JOINTS[stem]
            speed = t.get(stem + "_speed", F.MAX_JOINT_SPEED)
            parent_name = parent if parent == "torso" else side + parent
            hinge(side + stem, side + spec[0], side.upper() + spec[1], parent_name, side + child, anchor,
                  spec[2](lr), ranges(spec), speed, leg)

    order = {name: i for i, name in enumerate(F.FCP_ORDER)}
    built_bodies = tuple(
        Body(name, shape, size, mass, rsg_to_urdf(c), collider, limb)
        for name, shape, size, mass, c, collider, limb in bodies
    )
    built_joints = sorted(
        (
            Joint(name, eff, _fcp_id(name), nao, order[name], parent, child, rsg_to_urdf(anchor),
                  _unit(rsg_to_urdf(axis)), math.radians(rng[0]), math.radians(rng[1]), speed,
                  F.MAX_MOTOR_TORQUE, limb)
            for name, eff, nao, parent, child, anchor, axis, rng, speed, limb in joints
        ),
        key=lambda j: j.index,
    )
    feet = ("lfoot", "rfoot", "ltoe", "rtoe") if t["toe_length"] is not None else ("lfoot", "rfoot")
    return RobotModel(type_id, built_bodies, tuple(built_joints), feet=feet)
