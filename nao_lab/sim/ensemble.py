"""Several NAO engines as one: each trial played on one of them, drawn from its seed.

A search judged so (``sim=ensemble``) cannot lean on what one engine gets wrong: a candidate whose
get-up stands only on MuJoCo's contacts loses the trials drawn on pybullet's (issue 28: the MuJoCo
back get-up rose and fell back on the league's server in 16 of 16 starts). Each member plays as its
engine's preset file says (``conf/sim/<engine>.yaml``); a trial without a random stream (a noiseless
replay) plays on the first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nao_lab.robot import facts as F
from nao_lab.settings import CONF, coerce_fields, defaults_from


@dataclass(frozen=True)
@defaults_from("sim/ensemble")
class EnsembleSettings:
    """The ``sim`` group's schema for ``sim=ensemble`` (``conf/sim/ensemble.yaml`` documents each)."""

    engine: str = CONF
    members: tuple[str, ...] = CONF  # NAO engines with a backend (nao_lab.sim.engines), each as its preset file

    def __post_init__(self) -> None:
        coerce_fields(self, "sim")
        if self.engine != "ensemble":
            raise ValueError(f"sim.engine={self.engine!r}: these are an ensemble's settings")
        if len(self.members) < 1 or len(set(self.members)) != len(self.members):
            raise ValueError(f"sim.members={list(self.members)} must name one engine or more, each once")

    @property
    def cycle(self) -> float:
        return F.CYCLE


class EnsembleSimulator:
    """The simulators of an ensemble's members behind one simulator's face: ``reset`` draws the
    member a trial plays on; everything else is that member's."""

    def __init__(self, members: list) -> None:
        self.members = members
        self.current = members[0]

    def reset(self, pose: str, rng: np.random.Generator | None = None):
        self.current = self.members[int(rng.integers(len(self.members)))] if rng is not None else self.members[0]
        return self.current.reset(pose, rng)

    def start_from(self, *args, **kwargs):
        self.current = self.members[0]  # a recorded state is replayed on the first member
        return self.current.start_from(*args, **kwargs)

    def __getattr__(self, name: str):  # only what this class does not have itself: the member's
        return getattr(self.__dict__["current"], name)

    def close(self) -> None:
        for m in self.members:
            m.close()
