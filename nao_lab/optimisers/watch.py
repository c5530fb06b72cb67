"""What an optimisation shows as it goes (``recorder=rerun``): each generation's figures, the
generation's best candidate every ``recorder.every`` generations and the run's result, each
played once more in a world of this process with a recorder subscribed.

A recorded episode is the candidate's first trial again (its seed, the search's noise), so what
the viewer shows is what was scored; the workers' worlds are not touched. The result is played
as the summary's first fresh trial was. A failure to record (a viewer gone away) is logged once
and recording stops; the run goes on.
"""

from __future__ import annotations

import logging
from dataclasses import replace
from pathlib import Path

from nao_lab.behaviours.slots import SlotBehaviour
from nao_lab.optimisers.evaluator import EvalJob, SerialEvaluator, WorldSpec
from nao_lab.recorders.rerun import (EpisodeRecorder, RerunSettings, close_stream, open_stream, send_blueprint,
                                    send_generation)

log = logging.getLogger("nao_lab")


class EpisodeFilm:
    """Plays jobs in one world of its own and records each as an episode of ``rec``."""

    def __init__(self, rec, spec: WorldSpec, joints: bool = True, plots: Path | None = None) -> None:
        # a world a recorder watches may report more (a league robot's lean world: every body's pose)
        recording = getattr(spec.sim, "recording", None)
        self.rec, self.spec, self.joints = rec, replace(spec, sim=recording()) if recording else spec, joints
        self._evaluator: SerialEvaluator | None = None
        self.labels: list[str] = []
        self.plots = plots  # a directory: each episode's top view there too (mode=replay)

    def play(self, job: EvalJob, label: str):
        if self._evaluator is None:
            self._evaluator = SerialEvaluator(self.spec)
        env = self._evaluator.task.env
        recorder = EpisodeRecorder(self.rec, env.robot, label, self.joints, self.plots)
        env.hooks.subscribe(recorder)
        try:
            (outcome,) = self._evaluator.evaluate([job])
        finally:
            env.hooks.unsubscribe(recorder)
        self.labels += recorder.labels
        return outcome

    def close(self) -> None:
        if self._evaluator is not None:
            self._evaluator.close()
            self._evaluator = None


class RunWatcher:
    """An optimiser's recorder: ``generation`` after each generation, ``result`` at the end."""

    def __init__(self, settings: RerunSettings, spec: WorldSpec, eval_spec: WorldSpec, out_dir: Path, name: str,
                 resumed: bool = False) -> None:
        self.settings = settings
        self.rec = open_stream(settings, out_dir, name, keep=resumed)  # a resume records beside the first part
        self._search = EpisodeFilm(self.rec, spec, settings.joints)
        self._evaluation = EpisodeFilm(self.rec, eval_spec, settings.joints)
        self._broken = False

    def _safely(self, what: str, fn, *args) -> None:
        if self._broken:
            return
        try:
            fn(*args)
        except Exception as err:  # a viewer gone, a full disk: the run matters more than its film
            self._broken = True
            log.warning("recorder: %s failed (%s: %s); recording stops, the run goes on", what, type(err).__name__, err)

    def generation(self, g: int, row: dict, best: SlotBehaviour, seed: int) -> None:
        self._safely("the fitness curves", send_generation, self.rec, row)
        if g == 1 or g % self.settings.every == 0:
            self._safely(f"generation {g}'s episode", self._search.play, EvalJob(best, seed), f"gen_{g:04d}")

    def result(self, behaviour: SlotBehaviour, seed: int) -> None:
        self._safely("the result's episode", self._evaluation.play, EvalJob(behaviour, seed), "result")

    def close(self) -> None:
        self._search.close()
        self._evaluation.close()
        labels = self._search.labels + self._evaluation.labels
        self._safely("the layout", send_blueprint, self.rec, labels, True)
        close_stream(self.rec, self.settings.flush_timeout)
