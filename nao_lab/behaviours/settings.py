"""The ``behaviour`` group's schema: which slots are searched, how they are played, which file."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from nao_lab.behaviours.gait import NAMES as GAIT_PARAMS
from nao_lab.behaviours.slots import Profile
from nao_lab.settings import CONF, coerce_fields, defaults_from, within


# a walk-in kick's switch (task.switch_distance, switch_phase, switch_slow, switch_pace): what behaviour.switch may search
SWITCH_RANGES = {"distance": (0.0, 1.0), "phase": (0.0, 1.0), "slow": (0.0, 2.0), "pace": (0.0, 1.0)}


@dataclass(frozen=True)
@defaults_from("behaviour/slots")
class BehaviourSettings:
    """Defaults from ``conf/behaviour/slots.yaml`` (which documents each)."""

    slots: int = within(CONF, 1, 64)  # 64 x 21 parameters: far past what CMA-ES learns in a day
    symmetric: bool = CONF
    profile: Profile = CONF
    init_file: Optional[str] = CONF
    search_radius: float = within(CONF, 0.0, 360.0, open_lo=True)
    delta_min: float = CONF
    delta_max: float = CONF
    search_all_joints: bool = CONF
    gains: Dict[str, List[float]] = field(default_factory=dict)  # name -> [lower, upper]: PD gains searched with the slots
    switch: Dict[str, List[float]] = field(default_factory=dict)  # distance|phase -> [lower, upper]: a walk-in kick's switch
    file: Optional[str] = CONF
    name: str = CONF  # the kind of behaviour (behaviour=neural: a policy, NeuralBehaviourSettings)

    def __post_init__(self) -> None:
        coerce_fields(self, "behaviour")
        if self.name != "slots":
            raise ValueError(f"behaviour.name={self.name!r}: these are the slot behaviours' settings")
        if not 0 < self.delta_min <= self.delta_max:
            raise ValueError(f"behaviour.delta_min={self.delta_min}, delta_max={self.delta_max}: need 0 < min <= max")
        if not self.search_radius > 0:
            raise ValueError(f"behaviour.search_radius={self.search_radius} must be > 0 deg")
        for name, bounds in (self.gains or {}).items():
            if len(bounds) != 2 or not 0 <= bounds[0] <= bounds[1] or not all(map(math.isfinite, bounds)):
                raise ValueError(f"behaviour.gains.{name}={list(bounds)}: give [lower, upper] with 0 <= lower <= upper")
        for name, bounds in (self.switch or {}).items():
            if name not in SWITCH_RANGES:
                raise ValueError(f"behaviour.switch.{name}: no such switch: choose from {', '.join(SWITCH_RANGES)}")
            lo, hi = SWITCH_RANGES[name]
            if len(bounds) != 2 or not lo <= bounds[0] <= bounds[1] <= hi:
                raise ValueError(f"behaviour.switch.{name}={list(bounds)}: give [lower, upper] within [{lo:g}, {hi:g}]")

    @property
    def source(self) -> Optional[str]:
        """The file mode=evaluate and mode=replay play."""
        return self.file

    # the settings that decide how a slot behaviour plays, beside its task's: what an evaluation records
    PLAYED_WITH = ("behaviour.profile",)


@dataclass(frozen=True)
@defaults_from("behaviour/gait")
class GaitBehaviourSettings:
    """``behaviour=gait``: a parametric walk (``nao_lab.behaviours.gait``); defaults from
    ``conf/behaviour/gait.yaml`` (which documents each)."""

    name: str = CONF  # the kind of behaviour
    init_file: Optional[str] = CONF  # a gait file to search around (None: the engine's defaults)
    searched: List[str] = field(default_factory=list)  # the parameters CMA-ES searches (empty: all)
    search_radius: float = within(CONF, 0.0, 1.0, open_lo=True)  # share of each parameter's range around init_file's value
    file: Optional[str] = CONF  # the gait file mode=evaluate and mode=replay play

    def __post_init__(self) -> None:
        coerce_fields(self, "behaviour")
        if self.name != "gait":
            raise ValueError(f"behaviour.name={self.name!r}: these are the gait's settings")
        bad = [n for n in self.searched if n not in GAIT_PARAMS]
        if bad:
            raise ValueError(f"behaviour.searched: {bad[0]!r} is not a gait parameter: choose from {', '.join(GAIT_PARAMS)}")

    @property
    def source(self) -> Optional[str]:
        return self.file

    PLAYED_WITH = ()  # a gait file holds all of how it plays
