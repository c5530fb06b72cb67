"""The episode loop's named hooks: ``on_reset``, ``after_step``, ``on_episode_end``.

Recorders (a trace, Rerun) subscribe here and nowhere else, so the cycle loop stays the same
whatever is watching it. The contract (``NaoEnv``; tested): an episode's ``on_reset`` comes
before its first ``after_step``; one ``after_step`` per 20 ms cycle the agent sees, the cycles
of a kick's ball rolling on alone included (``CycleRecord.rollout``); the cycles that build a
start pose are no episode's and are not seen; ``on_episode_end`` fires once per episode,
whatever ends it: a terminating or truncating step (``max_cycles``), the task's own loop
(``NaoEnv.end_episode``, with the episode's outcome as ``reward_terms``), or, for an episode
left open (abandoned), the next reset or close. Each event carries a ``CycleRecord``, which
the recorder owns (nao_lab.recorders.records).
"""

from __future__ import annotations

from typing import Protocol

from nao_lab.recorders.records import CycleRecord


class Recorder(Protocol):
    def on_reset(self, record: CycleRecord) -> None: ...

    def after_step(self, record: CycleRecord) -> None: ...

    def on_episode_end(self, record: CycleRecord) -> None: ...


class EpisodeHooks:
    """Fans each event out to the subscribed recorders, in subscription order."""

    def __init__(self) -> None:
        self.recorders: list[Recorder] = []

    def subscribe(self, recorder: Recorder) -> None:
        self.recorders.append(recorder)

    def unsubscribe(self, recorder: Recorder) -> None:
        self.recorders.remove(recorder)

    def on_reset(self, record: CycleRecord) -> None:
        for r in self.recorders:
            r.on_reset(record)

    def after_step(self, record: CycleRecord) -> None:
        for r in self.recorders:
            r.after_step(record)

    def on_episode_end(self, record: CycleRecord) -> None:
        for r in self.recorders:
            r.on_episode_end(record)
