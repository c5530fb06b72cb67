"""A parametric gait: a walk engine whose few numbers CMA-ES searches (``behaviour=gait``).

The league's teams walk with engines of this kind (a periodic foot path solved into joint angles
by leg kinematics, with a little sensor feedback), and the dissertation's related work optimised
such parameters. Each cycle ``GaitPlayer.targets`` turns the stride's phase into the two feet's
places under the hips (forward ``x``, lift ``z``), solves each leg's sagittal chain (thigh and
shank lengths from the robot model's joint anchors) into hip pitch, knee and ankle pitch, keeps
the feet flat, sways the hips sideways over the stance foot, swings the arms against the legs,
and adds:

- damping from the gyroscope (ankle pitch from the pitch rate, hip and ankle roll from the roll
  rate): what keeps an open-loop cycle from growing a wobble into a fall;
- steering from the command (the target's bearing in the torso frame, rad, left positive, as a
  team's localisation gives it): the leg on the side to turn to yaws its foot out while it swings
  (the NAO's hip yaw-pitch joint, whose pitch the hip pitch takes back) and back in stance, so
  the body turns over it. (Steps of unequal length did not turn it: the feet slip.)

Everything starts from the stance the robot stands in: the amplitudes grow over ``ramp``
seconds, so the first steps are small. Angles are degrees in the server's raw sign (the NAO's:
hip pitch + forward, knee - bent, roll + toward the robot's left).

A ``GaitBehaviour`` is the named parameters plus what its file records of how it is played
(``gait_io``); ``GaitEncoding`` is CMA-ES's unit box over the parameters' bounds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from nao_lab.robot.model import RobotModel


@dataclass(frozen=True)
class Param:
    """One gait parameter: its default (a slow, safe walk) and the bounds it is searched in."""

    name: str
    default: float
    lower: float
    upper: float
    unit: str
    meaning: str


# the parameters, in the order an encoding lists them (a file names each, so the order is free)
PARAMS: tuple[Param, ...] = (
    Param("period", 0.5, 0.24, 1.2, "s", "a stride: both steps"),
    Param("step_length", 0.04, 0.0, 0.2, "m", "how far a foot travels under its hip in one step"),
    Param("step_height", 0.025, 0.005, 0.07, "m", "how high a swinging foot lifts"),
    Param("hip_height", 0.19, 0.15, 0.218, "m", "ankle below the hip in stance (0.22: a straight leg)"),
    Param("sway", 4.0, 0.0, 15.0, "deg", "hip roll that carries the torso over the stance foot"),
    Param("sway_phase", 0.0, -0.25, 0.25, "stride", "the sway's lead over the steps"),
    Param("double_support", 0.1, 0.0, 0.5, "share", "of each step with both feet down"),
    Param("lean", 5.0, -10.0, 25.0, "deg", "torso pitched forward (hip pitch of both legs)"),
    Param("ankle_offset", 0.0, -15.0, 15.0, "deg", "ankle pitch added to the flat foot's (toes up +)"),
    Param("width", 0.0, -5.0, 10.0, "deg", "hip roll of each leg outward (ankle roll keeps the foot flat)"),
    Param("arm_swing", 10.0, 0.0, 45.0, "deg", "shoulder pitch against the legs"),
    Param("arm_out", 10.0, 0.0, 45.0, "deg", "shoulder roll outward, clear of the body"),
    Param("ramp", 1.0, 0.2, 3.0, "s", "the amplitudes grow from the stance over this time"),
    Param("gyro_pitch", 0.0, -0.1, 0.1, "deg per deg/s", "ankle pitch from the torso's pitch rate"),
    Param("gyro_roll", 0.0, -0.1, 0.1, "deg per deg/s", "hip and ankle roll from the torso's roll rate"),
    Param("steer", 0.3, 0.0, 2.0, "rad per rad", "a stride turns this much per rad of the target's bearing"),
    Param("max_turn", 10.0, 0.0, 30.0, "deg", "the most a stride turns"),
)
PARAM = {p.name: p for p in PARAMS}
NAMES = tuple(p.name for p in PARAMS)


def defaults() -> dict[str, float]:
    return {p.name: p.default for p in PARAMS}


def check_params(values: dict[str, float], where: str) -> dict[str, float]:
    """``values`` as a full parameter set (missing ones at their defaults): an unknown name, a
    value that is not a finite number or lies outside its bounds is one line naming it."""
    out = defaults()
    for name, value in values.items():
        if name not in PARAM:
            raise ValueError(f"{where}: {name!r} is not a gait parameter: choose from {', '.join(NAMES)}")
        p = PARAM[name]
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{where}: {name}={value!r} is not a number") from None
        if not math.isfinite(v) or not p.lower <= v <= p.upper:
            raise ValueError(f"{where}: {name}={value!r} must be within [{p.lower:g}, {p.upper:g}] {p.unit}")
        out[name] = v
    return out


@dataclass(frozen=True)
class GaitBehaviour:
    """A gait's parameters (name -> value, every one of ``PARAMS``) and, as a slot behaviour's,
    what its file records of how it is played (``recorded``: config key -> value as written)."""

    params: dict[str, float]
    name: str = "gait"
    description: str = ""
    recorded: dict[str, str] = field(default_factory=dict, compare=False)
    gains: dict[str, float] = field(default_factory=dict)  # none: a gait plays in the world's own gains
    switch: dict[str, float] = field(default_factory=dict)  # none: a walk-in kick's switch is its slots'

    def __post_init__(self) -> None:
        object.__setattr__(self, "params", check_params(self.params, f"gait {self.name}"))

    def __getitem__(self, name: str) -> float:
        return self.params[name]


class Legs:
    """The NAO leg's sagittal chain, from the model's joint anchors: hip pitch to knee (thigh),
    knee to ankle pitch (shank)."""

    def __init__(self, robot: RobotModel) -> None:
        a = {n: np.asarray(robot.joint[n].anchor, float) for n in ("llj3", "llj4", "llj5")}
        self.thigh = float(np.linalg.norm(a["llj4"] - a["llj3"]))
        self.shank = float(np.linalg.norm(a["llj5"] - a["llj4"]))
        self.reach = self.thigh + self.shank

    def solve(self, x: float, z: float) -> tuple[float, float, float]:
        """(hip pitch, knee, ankle pitch) in rad for the ankle ``x`` forward of and ``z`` below
        the hip, the foot parallel to the hip's horizontal."""
        d = min(math.hypot(x, z), self.reach * 0.9999)
        l1, l2 = self.thigh, self.shank
        bend = math.pi - math.acos(max(-1.0, min(1.0, (l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2))))
        thigh = math.atan2(x, z) + math.acos(max(-1.0, min(1.0, (l1 * l1 + d * d - l2 * l2) / (2 * l1 * d))))
        return thigh, -bend, bend - thigh


# the joints a gait drives, by role (the NAO's perceptor names)
LEGS = {"l": ("llj2", "llj3", "llj4", "llj5", "llj6"), "r": ("rlj2", "rlj3", "rlj4", "rlj5", "rlj6")}  # and lj1: the turn
ARMS = {"l": ("laj1", "laj2", "laj3", "laj4"), "r": ("raj1", "raj2", "raj3", "raj4")}
# the arms' rest: down along the body, elbows bent in (FC Portugal's stance's arms)
ARM_REST = {"laj1": -90.0, "raj1": -90.0, "laj3": -90.0, "raj3": 90.0, "laj4": 0.0, "raj4": 0.0}


def check_robot(robot) -> None:
    """A gait walks a NAO (its leg chain, its joint names): anything else is one line."""
    if not isinstance(robot, RobotModel):
        raise ValueError(f"behaviour=gait walks the NAO types (robot=nao0 .. nao4); robot {getattr(robot, 'name', robot)} "
                         "has no gait here")


class GaitPlayer:
    """Plays a ``GaitBehaviour``: ``start(q)`` with the angles sensed (deg, model order), then
    each cycle ``targets(gyro, bearing)`` -> the coming cycle's targets (deg, model order)."""

    def __init__(self, gait: GaitBehaviour, robot: RobotModel, cycle: float) -> None:
        check_robot(robot)
        names = robot.joint_names
        missing = [n for side in ("l", "r") for n in LEGS[side] + ARMS[side] if n not in names]
        if missing:
            raise ValueError(f"behaviour=gait walks the NAO; this robot has no joint {missing[0]}")
        self.gait, self.cycle = gait, cycle
        self.legs = Legs(robot)
        self.index = {n: i for i, n in enumerate(names)}
        self.start(np.zeros(len(names)))

    def start(self, q_deg: np.ndarray) -> None:
        self.k = 0
        self.q0 = np.asarray(q_deg, float).copy()
        self.phase = 0.0  # of the stride, in [0, 1): the left foot swings in the first part
        self.steps = 0  # steps begun

    def _foot(self, psi: float, length: float, swing: float) -> tuple[float, float]:
        """A foot's (x forward of the hip, lift) at its own phase ``psi``: it swings from behind to
        in front over the first ``swing`` of the stride and is carried back in stance after."""
        if psi < swing:
            s = psi / swing
            return -length / 2 + length * (1 - math.cos(math.pi * s)) / 2, math.sin(math.pi * s)
        u = (psi - swing) / (1 - swing)
        return length / 2 - length * u, 0.0

    def targets(self, gyro: np.ndarray, bearing: float = 0.0, pace: float = 1.0) -> np.ndarray:
        """``pace``: the share of ``step_length`` to step (a walk-in kick slows near the ball)."""
        g, self.k = self.gait.params, self.k + 1
        t = self.k * self.cycle
        grow = min(1.0, t / g["ramp"])
        before = self.phase
        self.phase = (self.phase + self.cycle / g["period"]) % 1.0
        if self.phase < before:
            self.steps += 1
        swing = 0.5 * (1.0 - g["double_support"])
        cap = math.radians(g["max_turn"])
        turn = max(-cap, min(cap, g["steer"] * bearing))  # rad a stride: toward a target on the left, +
        out = self.q0.copy()
        pitch_rate, roll_rate = float(gyro[0]), float(gyro[1])
        sway = grow * math.radians(g["sway"]) * math.sin(2 * math.pi * (self.phase + g["sway_phase"]))
        sway += math.radians(g["gyro_roll"] * roll_rate)
        settle = min(1.0, t / 0.2)  # the stance itself reached from the sensed angles in 0.2 s
        for side, psi, sign in (("l", self.phase, 1.0), ("r", (self.phase + 0.5) % 1.0, -1.0)):
            x, lift = self._foot(psi, grow * pace * g["step_length"], swing)
            z = g["hip_height"] - grow * g["step_height"] * lift
            hip, knee, ankle = self.legs.solve(x, z)
            roll = sway + sign * math.radians(g["width"])
            # this leg turns the body when the turn is to its side: out in the air, back on the ground
            out_yaw = max(0.0, sign * turn) * (psi / swing if psi < swing else 1 - (psi - swing) / (1 - swing))
            i = self.index[f"{side}lj1"]
            out[i] = -math.sqrt(2) * math.degrees(out_yaw)  # the 45-degree axis: half its turn is yaw, half pitch
            legs = (roll, hip + math.radians(g["lean"]) - out_yaw, knee,
                    ankle + math.radians(g["ankle_offset"] + g["gyro_pitch"] * pitch_rate), -roll)
            for name, value in zip(LEGS[side], legs):
                i = self.index[name]
                out[i] = self.q0[i] + settle * (math.degrees(value) - self.q0[i])
            arm = {f"{side}aj1": ARM_REST[f"{side}aj1"] - sign * grow * g["arm_swing"] * math.cos(2 * math.pi * self.phase),
                   f"{side}aj2": sign * g["arm_out"], f"{side}aj3": ARM_REST[f"{side}aj3"],
                   f"{side}aj4": ARM_REST[f"{side}aj4"]}
            for name, value in arm.items():
                i = self.index[name]
                out[i] = self.q0[i] + settle * (value - self.q0[i])
        return out


class GaitEncoding:
    """CMA-ES's view of a gait: each searched parameter scaled to [0, 1] between its bounds (the
    whole range, or ``radius`` of it around an initial gait's value), as ``SlotEncoding`` does for
    slots; the parameters not searched keep the initial gait's values."""

    def __init__(self, init: GaitBehaviour | None = None, searched: tuple[str, ...] = NAMES, radius: float = 1.0) -> None:
        bad = [n for n in searched if n not in PARAM]
        if bad:
            raise ValueError(f"behaviour.searched: {bad[0]!r} is not a gait parameter: choose from {', '.join(NAMES)}")
        if not 0 < radius <= 1:
            raise ValueError(f"behaviour.search_radius={radius} must be in (0, 1] (a share of each parameter's range)")
        self.init = init or GaitBehaviour(defaults(), name="default")
        self.names = list(searched)
        lo, hi = [], []
        for n in self.names:
            p, v = PARAM[n], self.init.params[n]
            half = radius * (p.upper - p.lower)
            lo.append(max(p.lower, v - half) if radius < 1 else p.lower)
            hi.append(min(p.upper, v + half) if radius < 1 else p.upper)
        self.lower, self.upper = np.array(lo), np.array(hi)
        self.profile = None

    @property
    def dimension(self) -> int:
        return len(self.names)

    def decode(self, x: np.ndarray) -> GaitBehaviour:
        v = self.lower + np.clip(np.asarray(x, float), 0.0, 1.0) * (self.upper - self.lower)
        return GaitBehaviour({**self.init.params, **{n: float(a) for n, a in zip(self.names, v)}}, name="optimised")

    def encode(self, gait: GaitBehaviour) -> np.ndarray:
        v = np.array([gait.params[n] for n in self.names])
        span = self.upper - self.lower
        return np.where(span > 0, (np.clip(v, self.lower, self.upper) - self.lower) / np.where(span > 0, span, 1), 0.5)

    def initial(self) -> np.ndarray:
        return self.encode(self.init)
