"""The slot search space: a vector in [0, 1]^n <-> a slot behaviour.

Per slot: the searched joints' angles plus the slot's delta, 21 parameters for 20 joints
(``symmetric``: the 10 left joints plus delta, mirrored onto the right with the sign the
joint axes give: roll and yaw joints flip). Each parameter is scaled to [0, 1] between its
bounds, so CMA-ES works on a unit box with one sigma for all (as pycma's ScaleCoordinates
would): the joint's range, or with an initial solution ``init`` the interval of
``search_radius`` degrees around its value (eq. 6.5) within the range; deltas between
``delta_min`` and ``delta_max``; ``gains`` (name -> bounds) adds the PD gains the whole behaviour
is played with, after every slot's parameters (an engine that takes gains: the league's). With
``init``, a slot searches only the joints that the init
lists in that slot (an unlisted joint keeps its previous target, in execution and search);
with ``search_all`` it searches every controlled joint, an unlisted one centred on the target
it carries (the previous slot's, or ``start``'s for the first slot). ``slots`` beyond the
init's count are appended as copies of its last slot's targets (they start as a hold); fewer
than its count are refused.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from nao_lab.behaviours.slots import Profile, Slot, SlotBehaviour
from nao_lab.robot.model import RobotModel


@dataclass(frozen=True)
class Param:
    slot: int  # -1: the behaviour's, not a slot's (a gain)
    joint: str | None  # None: the slot's delta (or a gain)
    lower: float
    upper: float
    gain: str | None = None  # a PD gain searched with the slots (``gains``)
    switch: str | None = None  # a walk-in kick's switch searched with the slots (``switch``: distance, phase)


def _carried(init: SlotBehaviour, slots: int, start: dict[str, float] | None, delta: float,
             fill: bool) -> SlotBehaviour:
    """The init padded to ``slots`` (extra slots hold the last targets for ``delta`` s); with
    ``fill``, every slot lists every joint it carries (from ``start`` and the slots before)."""
    carried = dict(start or {})
    out = []
    for k in range(slots):
        src = init.slots[k] if k < len(init.slots) else Slot(delta, {})
        carried = {**carried, **src.targets}
        out.append(Slot(src.delta, dict(carried) if fill or k >= len(init.slots) else dict(src.targets)))
    # the rest kept: what the file records (a walk-in kick's switch, the gains) is the search's start too
    return replace(init, slots=tuple(out))


class SlotEncoding:
    def __init__(self, robot: RobotModel, slots: int, symmetric: bool = False, init: SlotBehaviour | None = None,
                 search_radius: float = 45.0, delta_min: float = 0.04, delta_max: float = 1.0,
                 search_all: bool = False, start: dict[str, float] | None = None,
                 profile: Profile = Profile.sinusoidal, gains: dict[str, tuple[float, float]] | None = None,
                 switch: dict[str, tuple[float, float]] | None = None) -> None:
        self.profile = Profile(profile)  # how every decoded behaviour is played
        if init is not None and slots < len(init.slots):  # never silently more than asked (a grid's slots=2,3 would match)
            raise ValueError(f"behaviour.slots={slots} is fewer than the {len(init.slots)} slots of the initial behaviour "
                             f"(behaviour.init_file): set behaviour.slots>={len(init.slots)}, or behaviour.init_file=null "
                             "to search from the joint ranges")
        if init is not None:
            init = _carried(init, slots, start if search_all else None,
                            (delta_min + delta_max) / 2, fill=search_all)
            slots = len(init.slots)
        if search_all and init is not None and start is None:
            raise ValueError("behaviour.search_all_joints needs the pose the behaviour starts from")
        if slots < 1:
            raise ValueError(f"behaviour.slots={slots} must be >= 1")
        if not 0 < delta_min <= delta_max:
            raise ValueError(f"behaviour delta bounds [{delta_min}, {delta_max}] must satisfy 0 < min <= max")
        self.robot, self.symmetric, self.slots = robot, symmetric, slots
        self.init = init
        controlled = list(robot.controlled_joints)
        searched_all = [j for j in controlled if j[0] == "l"] if symmetric else controlled
        self.fixed: list[dict[str, float]] = []  # per slot: joints listed by init but not searched (head)
        params: list[Param] = []
        for s in range(slots):
            listed = init.slots[s].targets if init is not None else None
            joints = [j for j in searched_all if listed is None or j in listed
                      or (symmetric and robot.mirror[j][0] in listed)]
            for j in joints:
                lo, hi = robot.joint[j].range_deg
                if listed is not None:
                    centre = self._init_value(listed, j)
                    centre = min(max(centre, lo), hi)  # FC Portugal's files may sit beyond a stop
                    lo, hi = max(lo, centre - search_radius), min(hi, centre + search_radius)
                params.append(Param(s, j, lo, hi))
            params.append(Param(s, None, delta_min, delta_max))
            self.fixed.append({j: v for j, v in (listed or {}).items() if j not in controlled})
        for name, (lo, hi) in (gains or {}).items():  # after every slot's: one set for the whole behaviour
            params.append(Param(-1, None, float(lo), float(hi), gain=name))
        for name, (lo, hi) in (switch or {}).items():  # the walk-in kick's switch, one for the whole behaviour
            params.append(Param(-1, None, float(lo), float(hi), switch=name))
        self.params = params
        self.lower = np.array([p.lower for p in params])
        self.upper = np.array([p.upper for p in params])
        self.names = [f"gain.{p.gain}" if p.gain else f"switch.{p.switch}" if p.switch else f"s{p.slot}.{p.joint or 'delta'}"
                      for p in params]

    def _init_value(self, listed: dict[str, float], joint: str) -> float:
        if joint in listed:
            return listed[joint]
        other, sign = self.robot.mirror[joint]
        return sign * listed[other]

    @property
    def dimension(self) -> int:
        return len(self.params)

    def decode(self, x: np.ndarray) -> SlotBehaviour:
        """Unit-box vector -> behaviour (values outside [0, 1] are clipped onto the bounds)."""
        v = self.lower + np.clip(np.asarray(x, float), 0.0, 1.0) * (self.upper - self.lower)
        slots: list[dict] = [dict(self.fixed[s]) for s in range(self.slots)]
        deltas = [0.0] * self.slots
        gains: dict[str, float] = {}
        switch: dict[str, float] = {}
        for p, value in zip(self.params, v):
            if p.gain:
                gains[p.gain] = float(value)
                continue
            if p.switch:
                switch[p.switch] = float(value)
                continue
            if p.joint is None:
                deltas[p.slot] = float(value)
                continue
            slots[p.slot][p.joint] = float(value)
            if self.symmetric:
                other, sign = self.robot.mirror[p.joint]
                if other != p.joint:
                    slots[p.slot][other] = float(sign * value) + 0.0
        return SlotBehaviour(tuple(Slot(d, t) for d, t in zip(deltas, slots)), name="optimised", profile=self.profile,
                             gains=gains, switch=switch)

    def encode(self, behaviour: SlotBehaviour) -> np.ndarray:
        """Behaviour -> unit-box vector (joints it does not list take the middle of their bounds)."""
        x = np.empty(self.dimension)
        for k, p in enumerate(self.params):
            slot = behaviour.slots[p.slot] if 0 <= p.slot < len(behaviour.slots) else None
            if p.gain:  # its own, or those its file records it was played with
                value = behaviour.gains.get(p.gain, float(behaviour.recorded.get(f"sim.{p.gain}", (p.lower + p.upper) / 2)))
            elif p.switch:  # likewise
                value = behaviour.switch.get(p.switch, float(behaviour.recorded.get(f"task.switch_{p.switch}",
                                                                                   (p.lower + p.upper) / 2)))
            elif p.joint is None:
                value = slot.delta if slot else (p.lower + p.upper) / 2
            elif slot is not None and (p.joint in slot.targets or (self.symmetric and self.robot.mirror[p.joint][0] in slot.targets)):
                value = self._init_value(slot.targets, p.joint)
            else:
                value = (p.lower + p.upper) / 2
            span = p.upper - p.lower
            x[k] = 0.5 if span <= 0 else (min(max(value, p.lower), p.upper) - p.lower) / span
        return x

    def initial(self) -> np.ndarray:
        """CMA-ES's starting mean: the init's values, else the middle of every bound."""
        return self.encode(self.init) if self.init is not None else np.full(self.dimension, 0.5)
