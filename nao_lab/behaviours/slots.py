"""Slot behaviours: an ordered list of slots, each a duration and joint targets.

Angles are degrees in the server's raw sign convention, keyed by perceptor name (``llj3``);
FC Portugal's sign-flipped convention exists only in its XML format (``xml_io``). A joint a
slot does not list keeps its previous target.

``SlotPlayer`` turns a behaviour into per-cycle target angles: each slot interpolates from
where the previous slot's targets left off (the first from the joints' angles when the
behaviour starts) to its own targets over ``delta`` seconds, with
- ``sinusoidal`` (the dissertation): start + (end - start) * (1 - cos(pi * t / delta)) / 2,
- ``linear`` (FC Portugal's engine): start + (end - start) * min(1, t / delta),
where t is the slot time at the end of the coming cycle (elapsed + cycle), so the first
cycle already moves and the last reaches the target. A slot ends once elapsed >= delta (its
time then restarts at 0 with the next slot), so deltas that are not multiples of the cycle
work. Targets are clamped to the joint ranges when sent; the next slot interpolates from the
unclamped target, as FC Portugal's engine does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

from nao_lab.robot.model import RobotModel

class Profile(StrEnum):
    """How a slot interpolates towards its targets."""

    sinusoidal = "sinusoidal"  # the dissertation's
    linear = "linear"  # FC Portugal's engine


PROFILES = tuple(p.value for p in Profile)


@dataclass(frozen=True)
class Slot:
    """One key frame: hold ``delta`` seconds to reach ``targets`` (joint -> degrees, raw sign)."""

    delta: float
    targets: dict[str, float]
    name: str | None = None


@dataclass(frozen=True)
class SlotBehaviour:
    """An ordered list of slots, the profile they are played with, and what the XML formats
    carry around them. ``recorded`` is what a nao-lab file says of the episode it was made for
    (config key -> value as written, e.g. ``task.after_move``: ``direct``; see ``xml_io``); a
    file records a behaviour's ``gains`` there too (``sim.kp_legs``: the world it is played in)."""

    slots: tuple[Slot, ...]
    name: str = "behaviour"
    description: str = ""
    auto_head: bool = False
    profile: Profile = Profile.sinusoidal
    recorded: dict[str, str] = field(default_factory=dict, compare=False)
    # the PD gains it is played with, where the engine takes them (the league's: kp_legs, kd_legs,
    # kp_rest, kd_rest), searched with its slots (behaviour.gains); empty: the world's own
    gains: dict[str, float] = field(default_factory=dict)
    # a walk-in kick's switch from the walk to the slots (``distance``, m; ``phase``, of the stride),
    # searched with its slots (behaviour.switch); its file records them as task.switch_*; empty: the task's
    switch: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.profile, Profile):
            if self.profile not in PROFILES:
                raise ValueError(f"behaviour.profile={self.profile!r}: choose one of {', '.join(PROFILES)}")
            object.__setattr__(self, "profile", Profile(self.profile))

    @property
    def duration(self) -> float:
        return sum(s.delta for s in self.slots)

    def cycles(self, cycle: float) -> int:
        """Cycles the player needs to finish every slot."""
        return sum(max(1, math.ceil(s.delta / cycle - 1e-9)) for s in self.slots)

    def joints(self) -> list[str]:
        seen: dict[str, None] = {}
        for s in self.slots:
            seen.update(dict.fromkeys(s.targets))
        return list(seen)


@dataclass
class SlotPlayer:
    """Plays a behaviour one cycle at a time, with its profile: ``targets(q)`` -> radians for every joint."""

    behaviour: SlotBehaviour
    robot: RobotModel
    cycle: float
    _slot: int = 0
    _elapsed: float = 0.0
    _start: np.ndarray | None = None  # unclamped targets at the current slot's start, rad
    _end: np.ndarray | None = None
    _listed: np.ndarray = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self._linear = self.behaviour.profile == Profile.linear
        names = self.robot.joint_names
        self._index = {n: i for i, n in enumerate(names)}
        self._lo = np.array([j.lower for j in self.robot.joints])
        self._hi = np.array([j.upper for j in self.robot.joints])
        # per slot: the unclamped end targets (rad), unlisted joints carrying the previous target
        self._ends: list[np.ndarray] = []
        self._masks: list[np.ndarray] = []
        for s in self.behaviour.slots:
            unknown = [j for j in s.targets if j not in self._index]
            if unknown:
                raise ValueError(f"slot lists joint {unknown[0]!r}, which NAO type {self.robot.type_id} does not have")
            mask = np.zeros(len(names), bool)
            end = np.zeros(len(names))
            for j, deg in s.targets.items():
                mask[self._index[j]] = True
                end[self._index[j]] = math.radians(deg)
            self._ends.append(end)
            self._masks.append(mask)

    @property
    def done(self) -> bool:
        return self._slot >= len(self.behaviour.slots)

    @property
    def slot_index(self) -> int:
        """0-based index of the slot being played (== number of slots when done)."""
        return self._slot

    def start(self, q: np.ndarray) -> None:
        """Begin at joint angles ``q`` (rad)."""
        self._slot, self._elapsed = 0, 0.0
        self._start = np.array(q, float)
        self._begin_slot()

    def _begin_slot(self) -> None:
        if self.done:
            return
        mask = self._masks[self._slot]
        self._end = np.where(mask, self._ends[self._slot], self._start)

    def targets(self) -> np.ndarray:
        """Targets (rad, clamped to the ranges) for the coming cycle; advances the slot clock."""
        if self._start is None:
            raise RuntimeError("call start(q) before targets()")
        if self.done:
            return np.clip(self._start, self._lo, self._hi)
        delta = self.behaviour.slots[self._slot].delta
        t = min(self._elapsed + self.cycle, delta)
        if self._linear:
            progress = t / delta
        else:
            progress = (1.0 - math.cos(math.pi * t / delta)) / 2.0
        out = self._start + (self._end - self._start) * progress
        self._elapsed += self.cycle
        if self._elapsed >= delta - 1e-9:  # the slot is over: the next starts from its targets
            self._start = self._end
            self._slot += 1
            self._elapsed = 0.0
            self._begin_slot()
        return np.clip(out, self._lo, self._hi)


class AfterMove(StrEnum):
    """How the joints reach a pose once a behaviour is over (``PoseMove``)."""

    harmonised = "harmonised"  # each limb's joints along a straight line, arriving together
    direct = "direct"  # the pose sent at once, each joint at its top speed
    fcp = "fcp"  # FC Portugal's harmonised pose: every cycle, all joints paced to arrive together


AFTER_MOVES = tuple(m.value for m in AfterMove)


class PoseMove:
    """Targets (degrees) that take the joints from where they are to a pose, once a behaviour is over.

    ``direct`` sends the pose at once, so every joint runs to it at its own top speed and the
    joints of a leg arrive one by one: folding the free legs of a robot that fell back, the hips
    arrive before the ankles and the feet cut through each other (the get-up's only fouls).
    ``harmonised`` moves each limb's joints along a straight line in joint space from the angles
    sensed when the move begins, all arriving together at the pace of the limb's joint with the
    farthest to go at its speed limit: a key frame per limb with the shortest delta the speed
    limits allow (per limb, so the legs do not wait for a long swing of the arms).
    ``fcp`` is FC Portugal's ``set_joints_target_position_direct(harmonize=True)``, how its poses
    (Zero_Bent_Knees after a get-up) are reached: each cycle, what is left after the motion in
    flight, over the whole pose, divided into as many cycles as its largest part needs at
    the top speed (``simspark/agent.py: direct_speeds``)."""

    def __init__(self, pose: np.ndarray, max_step: np.ndarray, limbs: list[str], mode: str) -> None:
        if mode not in AFTER_MOVES:
            raise ValueError(f"after_move={mode!r}: choose one of {', '.join(AFTER_MOVES)}")
        self.pose, self.mode = np.asarray(pose, float), mode
        self._step = np.asarray(max_step, float)  # degrees per cycle, per joint
        self._fcp_step = float(np.median(self._step))  # FC Portugal's one cap (7.03 deg a cycle), not type 2's ankles'
        self._limb = np.unique(limbs, return_inverse=True)[1]  # each joint's limb, as 0..L-1
        self.reset()

    @classmethod
    def for_robot(cls, robot: RobotModel, pose_deg: np.ndarray, cycle: float, mode: str) -> "PoseMove":
        return cls(pose_deg, np.degrees([j.max_speed for j in robot.joints]) * cycle, [j.limb for j in robot.joints], mode)

    def reset(self) -> None:
        self._start: np.ndarray | None = None  # the sensed angles when the move began
        self._k = 0

    def targets(self, q: np.ndarray, in_flight: np.ndarray | None = None) -> np.ndarray:
        """The coming cycle's targets. ``q`` (degrees) is read on the first call only, except by
        ``fcp``, which reads it and ``in_flight`` (degrees the commands sent but not yet realised
        will move each joint) every cycle."""
        if self.mode == "direct":
            return self.pose
        if self.mode == "fcp":
            pred = np.zeros_like(self.pose) if in_flight is None else np.asarray(in_flight, float)
            left = self.pose - np.asarray(q, float) - pred
            steps = math.ceil(np.abs(left).max() / self._fcp_step - 1e-9)
            # a target the tracker turns into left / steps of motion this cycle
            return self.pose if steps <= 1 else np.asarray(q, float) + pred + left / steps
        if self._start is None:
            self._start = np.asarray(q, float).copy()
            need = np.abs(self.pose - self._start) / self._step  # cycles each joint needs at top speed
            per_limb = np.zeros(self._limb.max() + 1)
            np.maximum.at(per_limb, self._limb, need)
            self._cycles = np.maximum(1, np.ceil(per_limb[self._limb] - 1e-9))
        self._k += 1
        return self._start + (self.pose - self._start) * np.minimum(1.0, self._k / self._cycles)
