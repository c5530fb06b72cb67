"""The episode loop's named hooks: ``on_reset``, ``after_step``, ``on_episode_end``.

Recorders (a trace for the rewards, later Rerun) subscribe here and nowhere else, so the
cycle loop stays the same whatever is watching it. The contract (``NaoEnv``; tested): an
episode's ``on_reset`` comes before its first ``after_step``; the cycles that build a start pose
are no episode's and are not seen; ``on_episode_end`` fires once per episode, whatever ends it:
a terminating step, the task's own loop (``NaoEnv.end_episode``), or, for an episode left open
(truncated by a wrapper the environment does not see, abandoned), the next reset or close.
"""

from __future__ import annotations

from typing import Protocol

from nao_lab.sim.simulator import Perception


class Recorder(Protocol):
    def on_reset(self, perception: Perception) -> None: ...

    def after_step(self, perception: Perception) -> None: ...

    def on_episode_end(self, perception: Perception) -> None: ...


class EpisodeHooks:
    """Fans each event out to the subscribed recorders, in subscription order."""

    def __init__(self) -> None:
        self.recorders: list[Recorder] = []

    def subscribe(self, recorder: Recorder) -> None:
        self.recorders.append(recorder)

    def on_reset(self, perception: Perception) -> None:
        for r in self.recorders:
            r.on_reset(perception)

    def after_step(self, perception: Perception) -> None:
        for r in self.recorders:
            r.after_step(perception)

    def on_episode_end(self, perception: Perception) -> None:
        for r in self.recorders:
            r.on_episode_end(perception)
