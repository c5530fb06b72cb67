"""An episode trace: the per-cycle record rewards are computed from."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nao_lab.recorders.records import CycleRecord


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

    def on_reset(self, r: CycleRecord) -> None:
        self.trace = EpisodeTrace()
        self.after_step(r)

    def after_step(self, r: CycleRecord) -> None:
        t = self.trace
        t.time.append(r.time)
        t.head_height.append(r.head_height)
        t.torso_height.append(float(r.body_pos[0, 2]))  # body 0 is the torso
        t.fouls.extend(r.fouls)

    def on_episode_end(self, r: CycleRecord) -> None:
        pass
