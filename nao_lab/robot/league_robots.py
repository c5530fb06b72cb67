"""The league's 2026 robots (the Booster T1 and K1) as the league's server defines them: read from
the MJCF files inside the installed ``rcsssmj`` package (``.venv/league``), never copied.

The MJCF names everything the protocol uses: each ``jointpos`` sensor ``q_<perceptor>`` is a
hinge's perception (``HJ (n q_llj4)``), each actuator triple ``<effector>_tau|_pos|_vel`` its
command (``(lle4 q dq kp kd tau)``). Read here, with the default classes applied: each hinge's
axis, range and torque limit (``actuatorfrcrange``), each body's mass, the torso's start height,
and the left-right mirror map (from the axes: a roll or yaw hinge turns the other way on the
other side). Standing height, stances and fall thresholds come from playing the model in its
world (``nao_lab.sim.league_play``). ``LeagueRobotSettings`` is the ``robot`` group's schema for
them (``conf/robot/t1.yaml``, ``k1.yaml``).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from nao_lab.errors import NaoLabError
from nao_lab.paths import LEAGUE_ENV
from nao_lab.settings import CONF, defaults_from

LEAGUE_ROBOTS = ("T1", "K1")
# rad/s: the pace nao-lab moves a league robot's joint to a pose with (a behaviour's after move):
# the server's PD law has no speed cap, so this is the NAO's (7.03 deg a cycle), not a motor's
POSE_SPEED = 6.1395
READY_BEND = 15.0  # deg: the ready stance's hip pitch -b, knee 2b, ankle pitch -b (torso upright, feet flat)
READY_ARMS = 75.0  # deg of shoulder roll that lowers the arms (the zero pose holds them out sideways)
HEAD_SITE = "head-vismarker"  # the MJCF's own marker of the head: the point a get-up's head height is
CAMERA_SITE = "camera"  # where the server's vision sees from (its frame: the head body's), in the head's body
FEET = ("lfoot", "rfoot")  # the MJCF's own markers of the feet (<name>-vismarker): a kick's kicking_foot names


@dataclass(frozen=True)
@defaults_from("robot/t1")
class LeagueRobotSettings:
    """The ``robot`` group's schema for the league's 2026 robots: which model of the server's."""

    model: str = CONF

    def __post_init__(self) -> None:
        if self.model not in LEAGUE_ROBOTS:
            raise ValueError(f"robot.model={self.model!r}: the league's 2026 robots are {', '.join(LEAGUE_ROBOTS)}")

    def build(self) -> "LeagueRobotSpec":
        return read_league_robot(self.model)


@dataclass(frozen=True)
class LeagueJoint:
    perceptor: str  # the perception's name without its q_ (llj4)
    effector: str  # the command's name (lle4)
    mjcf: str  # the hinge's name in the MJCF (Left_Knee_Pitch)
    axis: tuple[float, float, float]
    range_rad: tuple[float, float]
    max_torque: float  # N m, the actuator force range's bound
    body: str  # the body the hinge moves

    # what the slot players, encodings and environments read of any robot's joint (as the NAO's Joint)
    @property
    def name(self) -> str:
        return self.perceptor

    @property
    def lower(self) -> float:
        return self.range_rad[0]

    @property
    def upper(self) -> float:
        return self.range_rad[1]

    @property
    def range_deg(self) -> tuple[float, float]:
        return (math.degrees(self.range_rad[0]), math.degrees(self.range_rad[1]))

    @property
    def max_speed(self) -> float:
        return POSE_SPEED

    @property
    def limb(self) -> str:
        """head, larm, rarm, waist, lleg, rleg: the perceptor's first letters (hj, laj, tj, llj)."""
        side, kind = self.perceptor[0], self.perceptor[1]
        if side in "lr":
            return side + ("leg" if kind == "l" else "arm")
        return "head" if side == "h" else "waist"


@dataclass(frozen=True)
class Link:
    """One body on the way from the torso to the head: its place in its parent and its hinge."""

    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]  # w, x, y, z
    axis: tuple[float, float, float] | None = None  # its hinge's, in its own frame (None: fixed)
    perceptor: str | None = None


@dataclass(frozen=True)
class Visual:
    """A mesh the MJCF draws a body with (its ``visual`` class: no contact, no mass)."""

    body: str
    mesh: Path  # the STL file, inside the installed package
    pos: tuple[float, float, float]  # in the body's frame
    quat: tuple[float, float, float, float]  # w, x, y, z, in the body's frame
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)  # the mesh's (the right side mirrors the left's STL: 1 -1 1)


@dataclass(frozen=True)
class FootBox:
    """A foot's collision box, as the MJCF gives it in the foot's body."""

    body: str  # the body carrying the foot's marker (left_foot_link)
    pos: tuple[float, float, float]  # the box's centre in the body's frame
    half: tuple[float, float, float]  # half extents (MuJoCo's box size)
    chain: tuple["Link", ...] = ()  # torso -> the foot's body


@dataclass(frozen=True)
class LeagueRobotSpec:
    name: str
    source: Path  # the MJCF file read
    joints: tuple[LeagueJoint, ...]
    masses: dict[str, float]  # kg per body
    torso_height: float  # m, the torso body's position in the model (where the server places it)
    mirror: dict[str, tuple[str, float]]  # perceptor -> (its twin, sign)
    bodies: tuple[str, ...] = ()  # every body, the MJCF's order (the torso first)
    visuals: tuple[Visual, ...] = ()
    head_chain: tuple[Link, ...] = ()  # torso -> the head's body
    head_point: tuple[float, float, float] = (0.0, 0.0, 0.0)  # HEAD_SITE in the head's body
    camera_point: tuple[float, float, float] = (0.0, 0.0, 0.0)  # CAMERA_SITE in the head's body
    foot_boxes: dict[str, FootBox] = field(default_factory=dict)  # FEET -> its box (a kick's ball is placed by it)
    held_joints: tuple[str, ...] = field(default=("hj1", "hj2"))  # head and neck: held by a policy's tasks

    @property
    def mass(self) -> float:
        return sum(self.masses.values())

    @property
    def feet(self) -> tuple[str, ...]:
        return tuple(self.foot_boxes)

    @cached_property
    def box_half(self) -> dict[str, np.ndarray]:
        """Half extents of the boxes a ball is kept out of when placed: the feet's."""
        return {name: np.asarray(box.half) for name, box in self.foot_boxes.items()}

    def stance_boxes(self, stance: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """``box_half``'s boxes in the named stance: (centre, rotation) in the torso's frame."""
        q = self.pose_deg(stance)
        return {foot: self.foot_box_pose(foot, q) for foot in self.foot_boxes}

    @cached_property
    def ball_radius(self) -> float:
        """m, the ball of this robot's league: the installed server's."""
        return world_ball_radius()

    @property
    def type_id(self) -> str:
        """The robot's key, as a NAO's heterogeneous type is its: what a worker builds it from
        (``nao_lab.robot.build_robot``) and what a behaviour file records (``robot.model``)."""
        return self.name

    @cached_property
    def joint(self) -> dict[str, LeagueJoint]:
        return {j.perceptor: j for j in self.joints}

    @cached_property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.perceptor for j in self.joints)

    @cached_property
    def controlled_joints(self) -> tuple[str, ...]:
        return tuple(n for n in self.joint_names if n not in self.held_joints)

    def pose_deg(self, name: str) -> np.ndarray:
        """A named stance's joint angles (deg, ``joints`` order): ``zero``, every joint at 0 (the
        arms held out sideways), or ``bent_knees``, the ready stance (knees bent ``2 READY_BEND``,
        torso upright, feet flat, arms lowered ``READY_ARMS``)."""
        if name not in ("zero", "bent_knees"):
            raise ValueError(f"pose {name!r}: a league robot has zero and bent_knees (its ready stance)")
        bend, arms = (READY_BEND, READY_ARMS) if name == "bent_knees" else (0.0, 0.0)
        # both sides (the l/r prefix stripped); the left arm's roll lowers it when negative, the
        # right's when positive (the mirror map's sign of the roll)
        targets = {"lj1": -bend, "lj4": 2 * bend, "lj5": -bend, "aj2": -arms}
        q = np.zeros(len(self.joints))
        for k, j in enumerate(self.joints):
            side, rest = j.perceptor[0], j.perceptor[1:]
            if side in "lr":
                q[k] = targets.get(rest, 0.0) * (self.mirror[f"l{rest}"][1] if side == "r" else 1.0)
        return q

    def _head_frame(self, q_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The head body's position and rotation in the torso's frame, the joints at ``q_deg``."""
        return self._frame(self.head_chain, q_deg)

    def foot_box_pose(self, foot: str, q_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``foot``'s box centre and rotation in the torso's frame, the joints at ``q_deg``
        (where the lean world's truth is not at hand: the server's text)."""
        box = self.foot_boxes[foot]
        pos, rot = self._frame(box.chain, q_deg)
        return pos + rot @ np.asarray(box.pos), rot

    def _frame(self, chain: tuple[Link, ...], q_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        index = self._joint_index
        rot, pos = np.eye(3), np.zeros(3)
        for link in chain:
            pos = pos + rot @ np.asarray(link.pos)
            rot = rot @ quat_matrix(link.quat)
            if link.axis is not None:
                rot = rot @ _axis_matrix(link.axis, math.radians(q_deg[index[link.perceptor]]))
        return pos, rot

    def head_offset(self, q_deg: np.ndarray) -> np.ndarray:
        """The head's point (``HEAD_SITE``) in the torso's frame, the joints at ``q_deg``
        (``joints`` order): the head joints turn it, nothing else does."""
        pos, rot = self._head_frame(q_deg)
        return pos + rot @ np.asarray(self.head_point)

    def camera_pose(self, q_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Where the server's vision sees from, in the torso's frame: ``CAMERA_SITE``'s position
        and its rotation (the head body's: the site turns nothing)."""
        pos, rot = self._head_frame(q_deg)
        return pos + rot @ np.asarray(self.camera_point), rot

    @cached_property
    def _joint_index(self) -> dict[str, int]:
        return {j.perceptor: k for k, j in enumerate(self.joints)}

    def summary(self) -> str:
        lines = [f"{self.name} of the league's 2026 server ({self.source}): {len(self.joints)} hinges, "
                 f"{self.mass:.2f} kg, torso placed at {self.torso_height:.4f} m"]
        for j in self.joints:
            lo, hi = (math.degrees(x) for x in j.range_rad)
            twin = self.mirror.get(j.perceptor)
            lines.append(f"  {j.perceptor:5} {j.effector:5} {j.mjcf:22} [{lo:7.1f}, {hi:6.1f}] deg  {j.max_torque:5.1f} N m"
                         + (f"  mirror {twin[0]} x{twin[1]:+.0f}" if twin else ""))
        return "\n".join(lines)


def quat_matrix(q) -> np.ndarray:
    """A quaternion (w, x, y, z; any length) as its rotation matrix: the MJCF's body frames, and
    each cycle's torso pose of a league robot (``nao_lab.sim.league_sim``)."""
    w, x, y, z = (float(v) for v in q)
    n = math.sqrt(w * w + x * x + y * y + z * z) or 1.0
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _axis_matrix(axis: tuple[float, float, float], angle: float) -> np.ndarray:
    a = np.asarray(axis) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def mjcf_path(robot: str) -> Path:
    """The installed server's MJCF for ``robot`` (T1, K1); one line saying how to install it."""
    found = sorted(LEAGUE_ENV.glob(f"lib/python*/site-packages/rcsssmj/resources/robots/{robot}/robot.xml"))
    if not found:
        raise NaoLabError(f"robot {robot}: the league's server package is not installed in {LEAGUE_ENV} "
                          f"(`make setup` installs it from league/requirements.txt)")
    return found[-1]


def world_ball_radius() -> float:
    """m, the ball of the installed server's soccer world (its MJCF's ``ball`` sphere): what a kick
    places clear of a league robot's feet before any world is started."""
    found = sorted(LEAGUE_ENV.glob("lib/python*/site-packages/rcsssmj/resources/environments/soccer/world.xml"))
    if not found:
        raise NaoLabError(f"the league's server package is not installed in {LEAGUE_ENV} "
                          f"(`make setup` installs it from league/requirements.txt)")
    ball = ET.parse(found[-1]).getroot().find(".//geom[@name='ball']")
    return float(ball.get("size").split()[0])


def _floats(text: str | None, n: int, default: tuple) -> tuple:
    if text is None:
        return default
    values = tuple(float(x) for x in text.split())
    if len(values) != n:
        raise ValueError(f"{text!r}: {n} numbers expected")
    return values


def _class_defaults(root: ET.Element) -> dict[str, dict[str, str]]:
    """The joint attributes each default class sets (nested classes inherit their parent's)."""
    out: dict[str, dict[str, str]] = {}

    def walk(node: ET.Element, inherited: dict[str, str]) -> None:
        own = dict(inherited)
        joint = node.find("joint")
        if joint is not None:
            own.update(joint.attrib)
        out[node.get("class", "main")] = own
        for child in node.findall("default"):
            walk(child, own)

    top = root.find("default")
    if top is not None:
        walk(top, {})
    return out


def _body_of_site(root: ET.Element, site: str) -> str | None:
    for body in root.iter("body"):
        if any(s.get("name") == site for s in body.findall("site")):
            return body.get("name")
    return None


def read_league_robot(robot: str, path: Path | None = None) -> LeagueRobotSpec:
    path = path or mjcf_path(robot)
    root = ET.parse(path).getroot()
    classes = _class_defaults(root)
    hinges: dict[str, tuple[dict[str, str], str]] = {}
    masses: dict[str, float] = {}
    world = root.find("worldbody")
    torso = world.find("body")
    torso_height = _floats(torso.get("pos"), 3, (0.0, 0.0, 0.0))[2]

    compiler = root.find("compiler")
    mesh_dir = path.parent / (compiler.get("meshdir", "") if compiler is not None else "")
    meshes = {m.get("name"): (mesh_dir / m.get("file"), _floats(m.get("scale"), 3, (1.0, 1.0, 1.0)))
              for m in root.iter("mesh") if m.get("file")}
    bodies: list[str] = []
    visuals: list[Visual] = []
    sensed = {s.get("joint"): s.get("name").removeprefix("q_") for s in root.find("sensor").findall("jointpos")}
    head: list = []  # (chain, point) of the body holding HEAD_SITE
    feet: dict[str, FootBox] = {}
    camera: list = []  # (body, point) of CAMERA_SITE

    def walk(body: ET.Element, chain: tuple[Link, ...] = ()) -> None:
        bodies.append(body.get("name"))
        hinge = body.find("joint")
        if chain or body is not torso:  # the torso is the frame the chain starts in
            axis = None
            if hinge is not None and hinge.get("name") in sensed:
                attrs = dict(classes.get("main", {}))
                attrs.update(classes.get(hinge.get("class", "main"), {}))
                attrs.update(hinge.attrib)
                axis = _floats(attrs.get("axis"), 3, (0.0, 0.0, 1.0))
            chain = chain + (Link(_floats(body.get("pos"), 3, (0.0, 0.0, 0.0)),
                                  _floats(body.get("quat"), 4, (1.0, 0.0, 0.0, 0.0)), axis,
                                  sensed.get(hinge.get("name")) if axis is not None else None),)
        for site in body.findall("site"):
            if site.get("name") == HEAD_SITE:
                head[:] = [chain, _floats(site.get("pos"), 3, (0.0, 0.0, 0.0))]
            if site.get("name") == CAMERA_SITE:
                if site.get("quat") is not None:
                    raise NaoLabError(f"{path}: the {CAMERA_SITE} site is turned in its body: nao-lab reads it unturned")
                camera[:] = [body.get("name"), _floats(site.get("pos"), 3, (0.0, 0.0, 0.0))]
            foot = site.get("name", "").removesuffix("-vismarker")
            if foot in FEET:
                boxes = [g for g in body.findall("geom") if g.get("class") == "collision" and g.get("type") == "box"]
                if len(boxes) != 1:
                    raise NaoLabError(f"{path}: the {foot} body {body.get('name')} has {len(boxes)} collision boxes, not one")
                feet[foot] = FootBox(body.get("name"), _floats(boxes[0].get("pos"), 3, (0.0, 0.0, 0.0)),
                                     _floats(boxes[0].get("size"), 3, (0.0, 0.0, 0.0)), chain)
        for g in body.findall("geom"):
            if g.get("class") == "visual" and g.get("mesh") in meshes:
                mesh, scale = meshes[g.get("mesh")]
                visuals.append(Visual(body.get("name"), mesh, _floats(g.get("pos"), 3, (0.0, 0.0, 0.0)),
                                      _floats(g.get("quat"), 4, (1.0, 0.0, 0.0, 0.0)), scale))
        inertial = body.find("inertial")
        if inertial is not None:
            masses[body.get("name")] = float(inertial.get("mass"))
        for j in body.findall("joint"):
            attrs = dict(classes.get("main", {}))
            attrs.update(classes.get(j.get("class", "main"), {}))
            attrs.update(j.attrib)
            hinges[j.get("name")] = (attrs, body.get("name"))
        for child in body.findall("body"):
            walk(child, chain)

    walk(torso)
    if not head:
        raise NaoLabError(f"{path}: no site {HEAD_SITE!r}: the head's height cannot be told")
    effectors = {}
    for a in root.find("actuator"):
        name = a.get("name", "")
        if name.endswith("_pos"):
            effectors[a.get("joint")] = name[:-4]
    joints = []
    for sensor in root.find("sensor").findall("jointpos"):
        perceptor, mjcf = sensor.get("name").removeprefix("q_"), sensor.get("joint")
        attrs, body = hinges[mjcf]
        lo, hi = _floats(attrs.get("range"), 2, (-math.pi, math.pi))
        torque = max(abs(t) for t in _floats(attrs.get("actuatorfrcrange"), 2, (0.0, 0.0)))
        joints.append(LeagueJoint(perceptor, effectors[mjcf], mjcf, _floats(attrs.get("axis"), 3, (0.0, 0.0, 1.0)),
                                  (lo, hi), torque, body))
    by_name = {j.perceptor: j for j in joints}
    mirror = {}
    for j in joints:
        twin = by_name.get({"l": "r", "r": "l"}.get(j.perceptor[0], "?") + j.perceptor[1:])
        if twin is None:
            continue
        # the mirror through the sagittal plane (y -> -y) maps an angular velocity (x, y, z) to
        # (-x, y, -z): a roll or yaw hinge whose twin has the same axis turns the other way
        reflected = (-j.axis[0], j.axis[1], -j.axis[2])
        sign = sum(a * b for a, b in zip(reflected, twin.axis))
        if not math.isclose(abs(sign), 1.0, abs_tol=1e-6):
            raise NaoLabError(f"{path}: {j.mjcf} and {twin.mjcf} are not mirror images (axes {j.axis}, {twin.axis})")
        mirror[j.perceptor] = (twin.perceptor, math.copysign(1.0, sign))
    head_body = _body_of_site(root, HEAD_SITE)
    if not camera or camera[0] != head_body:
        raise NaoLabError(f"{path}: no {CAMERA_SITE!r} site in the head's body {head_body}: its vision cannot be read")
    if set(feet) != set(FEET):
        raise NaoLabError(f"{path}: no foot marker {sorted(set(FEET) - set(feet))[0]}-vismarker: its feet cannot be told")
    return LeagueRobotSpec(robot, path, tuple(joints), masses, torso_height, mirror, tuple(bodies), tuple(visuals),
                           head[0], head[1], camera[1], foot_boxes={k: feet[k] for k in FEET})
