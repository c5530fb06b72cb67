"""The ``behaviour`` group's schema: which slots are searched, how they are played, which file."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from nao_lab.behaviours.slots import Profile
from nao_lab.settings import coerce_fields, within


@dataclass(frozen=True)
class BehaviourSettings:
    """Defaults as ``conf/behaviour/slots.yaml`` (which documents each; tests compare)."""

    slots: int = within(5, 1, 64)  # 64 x 21 parameters: far past what CMA-ES learns in a day
    symmetric: bool = True
    profile: Profile = Profile.sinusoidal
    init_file: Optional[str] = None
    search_radius: float = within(45.0, 0.0, 360.0, open_lo=True)
    delta_min: float = 0.06
    delta_max: float = 1.0
    search_all_joints: bool = False
    file: Optional[str] = None
    name: str = "slots"  # the kind of behaviour (behaviour=neural: a policy, NeuralBehaviourSettings)

    def __post_init__(self) -> None:
        coerce_fields(self, "behaviour")
        if self.name != "slots":
            raise ValueError(f"behaviour.name={self.name!r}: these are the slot behaviours' settings")
        if not 0 < self.delta_min <= self.delta_max:
            raise ValueError(f"behaviour.delta_min={self.delta_min}, delta_max={self.delta_max}: need 0 < min <= max")
        if not self.search_radius > 0:
            raise ValueError(f"behaviour.search_radius={self.search_radius} must be > 0 deg")
