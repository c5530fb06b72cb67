"""An episode trace: the per-cycle record rewards are computed from."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nao_lab.sim.simulator import Perception


@dataclass
class EpisodeTrace:
    """Per-cycle time, head height and torso height, plus every foul, as plain lists."""

    time: list[float] = field(default_factory=list)
    head_height: list[float] = field(default_factory=list)
    torso_height: list[float] = field(default_factory=list)
    fouls: list[tuple[float, tuple[str, str], float]] = field(default_factory=list)

    def as_arrays(self) -> dict[str, np.ndarray]:
        return {"time": np.array(self.time), "head_height": np.array(self.head_height),
                "torso_height": np.array(self.torso_height)}


class TraceRecorder:
    """Fills an ``EpisodeTrace`` from the episode hooks; ``trace`` is the current episode's."""

    def __init__(self) -> None:
        self.trace = EpisodeTrace()

    def on_reset(self, p: Perception) -> None:
        self.trace = EpisodeTrace()
        self.after_step(p)

    def after_step(self, p: Perception) -> None:
        t = self.trace
        t.time.append(p.time)
        t.head_height.append(float(p.head_pos[2]))
        t.torso_height.append(float(p.torso_pos[2]))
        t.fouls.extend((f.time, f.pair, f.depth) for f in p.fouls)

    def on_episode_end(self, p: Perception) -> None:
        pass
