"""CMA-ES over slot behaviours: pycma's ask / evaluate / tell, with the run's records.

The loop asks pycma for candidates (unit-box vectors, ``SlotEncoding``), hands the decoded
behaviours to an ``Evaluator`` (``trials`` episodes each, seeds from the run seed, the
generation, the candidate and the trial: so a seed's result does not depend on the workers),
and tells pycma the negated mean fitness (pycma minimises; a NaN, from a failed simulation,
is scored below the generation's worst and logged). A run directory receives
``generations.csv`` (one row a generation), ``best.xml`` / ``best_fcp.xml`` (the best mean
fitness so far, kept current), ``checkpoint.pkl`` (atomic, every ``checkpoint_every``
generations, on Ctrl-C and at the end) and, at the end, ``favourite.xml`` (pycma's mean),
``result.xml`` (whichever of best and favourite scored higher over the summary's fresh
trials) and ``summary.json`` (``RunSummary``), all XML in both formats.
A checkpoint bundles pycma's whole state, numpy's global random state (pycma samples from
it), the counters and the best so far, so ``resume`` continues to exactly the result of an
uninterrupted run.
"""

from __future__ import annotations

import contextlib
import csv
import difflib
import logging
import math
import pickle
import time
import warnings
from dataclasses import asdict, dataclass, field, replace
from enum import StrEnum
from pathlib import Path
from typing import Any, Optional

import numpy as np

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import SlotBehaviour
from nao_lab.errors import NaoLabError
from nao_lab.optimisers import checkpoints
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import Bar, EvalJob, Evaluator
from nao_lab.plain_files import read_json
from nao_lab.plots import plot_fitness
from nao_lab.records import write_json
from nao_lab.robot.model import RobotModel
from nao_lab.settings import CONF, coerce_fields, defaults_from, within
from nao_lab.stats import finite_mean
from nao_lab import tasks
from nao_lab.tasks.getup import GetUpSettings


def _cma():
    """pycma, imported when a search starts: it imports matplotlib's pyplot (a second of every
    command line's start, an error's included)."""
    with warnings.catch_warnings():  # pycma warns that matplotlib (its plots) is absent
        warnings.simplefilter("ignore")
        import cma
    return cma


log = logging.getLogger("nao_lab")
CSV_FIELDS = ["generation", "evaluations", "best", "mean", "median", "std", "sem_best", "success_rate", "fouls", "wall_time"]


class EvaluatorKind(StrEnum):
    process = "process"  # worker processes on this machine
    ray = "ray"  # Ray actors: a local Ray, or a cluster (ray_address)


@dataclass(frozen=True)
@defaults_from("optimiser/cma")
class CmaSettings:
    """The ``optimiser`` group's schema for ``optimiser=cma``, defaults from ``conf/optimiser/cma.yaml``
    (which documents each)."""

    name: str = CONF
    popsize: int = within(CONF, 2, 10_000)
    sigma0: float = within(CONF, 0.0, 1.0, open_lo=True)  # in the unit box of the encoding: beyond 1 it is wider than the box
    seed: int = within(CONF, 0, 2**32 - 1)  # pycma seeds numpy's generator, which takes 32 bits
    max_generations: int = within(CONF, 0, 10_000_000)
    max_wall_time: float = within(CONF, 0.0, 1e7)  # s; 0 = no limit (1e7 s: about 116 days)
    target_fitness: Optional[float] = CONF
    trials: int = within(CONF, 1, 10_000)
    workers: int = within(CONF, 0, 4096)  # worker processes; 0 = all cores
    checkpoint_every: int = within(CONF, 1, 10_000_000)
    summary_trials: int = within(CONF, 0, 1_000_000)
    evaluator: EvaluatorKind = CONF
    ray_address: Optional[str] = CONF
    options: dict[str, Any] = field(default_factory=dict)  # passed to pycma as they are (names checked at the start)

    def __post_init__(self) -> None:
        coerce_fields(self, "optimiser")
        if self.name != "cma":
            raise ValueError(f"optimiser.name={self.name!r}: these are CMA-ES's settings")


@dataclass(frozen=True)
class RunSummary:
    """What a run leaves in ``summary.json``: the task's figures over ``summary_trials`` fresh
    trials (noise on) of the best behaviour (get-up: Table 5.1's success rate with its 95%
    Wilson interval, mean time to stand, fouls; kick: distance, straightness, falls, fouls),
    beside the run's own: first_success_generation (first generation with a successful trial;
    None: never), best_generation (where the best mean fitness was found), total_generations,
    evaluations, best_fitness, wall_time (s), stop (why it stopped).
    """

    figures: dict
    first_success_generation: int | None
    best_generation: int | None
    total_generations: int
    evaluations: int
    best_fitness: float
    wall_time: float
    stop: str

    def record(self) -> dict:
        """The flat record written to summary.json (the task's figures first)."""
        out = dict(self.figures)
        out.update({k: v for k, v in asdict(self).items() if k != "figures"})
        return out


def trial_seed(run_seed: int, generation: int, candidate: int, trial: int) -> int:
    return int(np.random.SeedSequence([run_seed, generation, candidate, trial]).generate_state(1)[0])


@dataclass
class _State:
    """What a checkpoint holds besides pycma itself."""

    generation: int = 0
    evaluations: int = 0
    wall_time: float = 0.0
    best_fitness: float = -math.inf
    best_x: list[float] | None = None
    best_generation: int | None = None
    first_success_generation: int | None = None
    last_success_rate: float = 0.0
    stop: str = ""  # why the search stopped ("" while it runs)
    finished: bool = False  # the summary is written: nothing left to run


class CmaRun:
    def __init__(self, encoding: SlotEncoding, evaluator: Evaluator, settings: CmaSettings, out_dir: Path,
                 robot: RobotModel, deterministic: bool, config_yaml: str = "",
                 summary_evaluator=None, task_settings=None, skill: str = "get-up",
                 recorded: dict[str, str] | None = None, watcher=None) -> None:
        self.encoding, self.evaluator, self.settings = encoding, evaluator, settings
        self.watcher = watcher  # nao_lab.optimisers.watch.RunWatcher, or None: nothing recorded
        # the task's settings choose its summary figures (None: the get-up's defaults)
        self.task_settings = task_settings if task_settings is not None else GetUpSettings()
        self.skill = skill
        self.recorded = dict(recorded or {})  # what the XML files record of how they are played
        # the summary's fresh trials run with evaluation noise on: a callable building that evaluator
        self.summary_evaluator = summary_evaluator
        self.out, self.robot, self.config_yaml = Path(out_dir), robot, config_yaml
        # without noise every trial of a candidate is the same episode: run it once
        self.trials = 1 if deterministic else settings.trials
        try:
            self.out.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise NaoLabError(f"{self.out}: the run directory cannot be made ({err.strerror})") from None

    # -- checkpoints -------------------------------------------------------------------------
    def _checkpoint(self, es, state: _State) -> None:
        blob = {"es": es, "state": state, "np_random": np.random.get_state(), "config": self.config_yaml,
                "task": getattr(self.task_settings, "name", "")}
        checkpoints.save(self.out / "checkpoint.pkl", blob)

    @staticmethod
    def load_checkpoint(run_dir: Path) -> dict:
        """The run's checkpoint, authenticated before it is unpickled (``checkpoints.load``)."""
        return checkpoints.load(Path(run_dir) / "checkpoint.pkl", f"resume={run_dir}")

    def check_checkpoint(self, checkpoint: dict) -> None:
        """Refuse a checkpoint this run's search space or population cannot continue."""
        es = checkpoint["es"]
        task = getattr(self.task_settings, "name", "")
        if checkpoint.get("task") and task and checkpoint["task"] != task:
            raise NaoLabError(f"the checkpoint is of a task={checkpoint['task']} run, this config's task={task}")
        if es.N != self.encoding.dimension:
            raise NaoLabError(f"the checkpoint searches {es.N} parameters, this config {self.encoding.dimension}: "
                              "resume it with the config it was made with")
        if es.popsize != self.settings.popsize:
            raise NaoLabError(f"the checkpoint's popsize is {es.popsize}, this config's {self.settings.popsize}")

    def stop_reason(self, checkpoint: dict) -> str:
        """Why the checkpoint's run would stop before another generation, under this budget ("": it would not)."""
        state = checkpoint["state"]
        return self._stop_reason(checkpoint["es"], state, time.time() - state.wall_time)

    def finished_summary(self, checkpoint: dict) -> RunSummary:
        """The summary of a run that finished (read back, nothing run)."""
        state = checkpoint["state"]
        path = self.out / "summary.json"
        record = read_json(path, f"resume={self.out}") if path.exists() else {}
        record = record if isinstance(record, dict) else {}
        keys = {f for f in RunSummary.__dataclass_fields__ if f != "figures"}
        return RunSummary({k: v for k, v in record.items() if k not in keys}, state.first_success_generation,
                          state.best_generation, state.generation, state.evaluations, state.best_fitness,
                          state.wall_time, getattr(state, "stop", "") or record.get("stop", ""))

    # -- the loop ----------------------------------------------------------------------------
    def run(self, resume: dict | None = None) -> RunSummary:
        s = self.settings
        if resume is None:
            es = _new_strategy(self.encoding.initial(), s)
            state = _State()
            self._write_csv_header()
            self._cma_log = _cma().CMADataLogger(self.cma_prefix).register(es)
        else:
            es, state = resume["es"], resume["state"]
            state.finished, state.stop = False, ""  # an old checkpoint's state has neither; a finished one goes on
            np.random.set_state(resume["np_random"])
            self._truncate_csv(state.generation)
            prefix = Path(self.cma_prefix)
            _truncate_cma_log(prefix, state.generation)
            # pycma writes its files at the first generation's end: a run stopped before that has none to append to
            started_log = state.generation > 0 and (prefix / "fit.dat").exists()
            self._cma_log = _cma().CMADataLogger(self.cma_prefix, append=started_log).register(es, append=started_log)
            log.info("resumed at generation %d (%d evaluations)", state.generation, state.evaluations)
        started = time.time() - state.wall_time
        bar = _progress(s, state)
        last_good = pickle.dumps((es, state, np.random.get_state()))
        try:
            # closed when the loop ends whichever way, before the lines below (not in tqdm's __del__ at exit)
            with contextlib.closing(bar):
                stop = self._stop_reason(es, state, started)  # before any generation: a budget already spent runs none
                while not stop:
                    self._generation(es, state, started)
                    last_good = pickle.dumps((es, state, np.random.get_state()))
                    bar(state)
                    if state.generation % s.checkpoint_every == 0:
                        self._checkpoint(es, state)
                    stop = self._stop_reason(es, state, started)
                bar(state, done=True)
        except KeyboardInterrupt:
            es, state, rng = pickle.loads(last_good)
            np.random.set_state(rng)
            self._checkpoint(es, state)
            log.warning("interrupted: checkpoint of generation %d written to %s; resume with resume=%s",
                        state.generation, self.out / "checkpoint.pkl", self.out)
            plot_fitness(self.out, self._title())
            raise
        state.stop = stop
        self._checkpoint(es, state)
        log.info("stopped after generation %d: %s", state.generation, stop)
        plot_fitness(self.out, self._title())
        try:
            summary = self._summarise(state, stop, es)
        except KeyboardInterrupt:
            log.warning("interrupted during the summary: the search's checkpoint (generation %d) is in %s; resume "
                        "with resume=%s to run the summary", state.generation, self.out / "checkpoint.pkl", self.out)
            raise
        state.finished = True
        self._checkpoint(es, state)
        return summary

    def _stop_reason(self, es, state: _State, started: float) -> str:
        s = self.settings
        if state.generation >= s.max_generations:
            return f"max_generations={s.max_generations}"
        if s.max_wall_time and time.time() - started >= s.max_wall_time:
            return f"max_wall_time={s.max_wall_time} s"
        if s.target_fitness is not None and state.best_fitness >= s.target_fitness:
            return f"target_fitness={s.target_fitness} reached"
        reasons = es.stop()
        return ", ".join(f"pycma {k}" for k in reasons) if reasons else ""

    def _generation(self, es, state: _State, started: float) -> None:
        X = es.ask()
        g = state.generation + 1
        jobs = [EvalJob(self.encoding.decode(x), trial_seed(self.settings.seed, g, i, t))
                for i, x in enumerate(X) for t in range(self.trials)]
        outs = self.evaluator.evaluate(jobs)
        per = [outs[i * self.trials:(i + 1) * self.trials] for i in range(len(X))]
        means = np.array([np.mean([o.fitness for o in p]) for p in per])
        sems = np.array([np.std([o.fitness for o in p], ddof=1) / math.sqrt(len(p)) if len(p) > 1 else 0.0 for p in per])
        bad = ~np.isfinite(means)
        if bad.any():
            log.warning("generation %d: %d candidates failed in simulation; scored below the worst", g, int(bad.sum()))
            worst = means[~bad].min() if (~bad).any() else 0.0
            means = np.where(bad, worst - 1.0, means)
        es.tell(X, (-means).tolist())
        self._cma_log.add()  # pycma's own data files: cma.plot("<run>/outcmaes/") draws the run
        state.generation = g
        state.evaluations += len(jobs)
        state.wall_time = time.time() - started
        stood = [o.success for o in outs]
        state.last_success_rate = float(np.mean(stood))
        if any(stood) and state.first_success_generation is None:
            state.first_success_generation = g
        k = int(np.argmax(means))
        if means[k] > state.best_fitness:
            state.best_fitness, state.best_x, state.best_generation = float(means[k]), [float(v) for v in X[k]], g
            self._write_xml(self.encoding.decode(X[k]), "best", "the best candidate sampled")
        row = dict(generation=g, evaluations=state.evaluations, best=float(means.max()), mean=float(means.mean()),
                   median=float(np.median(means)), std=float(means.std()), sem_best=float(sems[k]),
                   success_rate=float(np.mean(stood)), fouls=int(sum(o.fouls for o in outs)),
                   wall_time=round(state.wall_time, 2))
        try:
            with (self.out / "generations.csv").open("a", newline="") as fh:
                csv.DictWriter(fh, CSV_FIELDS).writerow(row)
        except OSError as err:  # a full disk, say: the last checkpoint is still there to resume from
            raise NaoLabError(f"{self.out / 'generations.csv'}: cannot be written ({err.strerror}); resume with "
                              f"resume={self.out} once there is room") from None
        if self.watcher is not None:
            self.watcher.generation(g, row, self.encoding.decode(X[k]), jobs[k * self.trials].seed)

    def _write_csv_header(self) -> None:
        with (self.out / "generations.csv").open("w", newline="") as fh:
            csv.DictWriter(fh, CSV_FIELDS).writeheader()

    def _truncate_csv(self, generation: int) -> None:
        """Drop rows past the checkpoint (written before an interruption), so the file matches."""
        path = self.out / "generations.csv"
        if not path.exists():
            self._write_csv_header()
            return
        with path.open() as fh:  # a row cut short by the interruption goes too
            rows = [r for r in csv.DictReader(fh) if (r.get("generation") or "").isdigit()
                    and int(r["generation"]) <= generation and None not in r.values()]
        with path.open("w", newline="") as fh:
            w = csv.DictWriter(fh, CSV_FIELDS)
            w.writeheader()
            w.writerows(rows)

    def _summarise(self, state: _State, stop: str, es=None) -> RunSummary:
        """Fresh trials of the best candidate and of pycma's mean (its "favourite": on a noisy
        problem the luckiest candidate's mean over a few trials flatters it); the one with the
        higher mean fitness over ``summary_trials`` is the run's result, written to
        ``result.xml`` / ``result_fcp.xml`` (``best.xml`` stays the best candidate sampled)."""
        if state.best_x is None:  # no generation ran: no candidate to judge
            summary = summarise_trials(self.task_settings, [], state, stop)
            summary = replace(summary, figures=dict(summary.figures, unjudged=f"no generation ran: {stop}"))
            write_json(self.out / "summary.json", summary.record())
            return summary
        shapes = {"best": self.encoding.decode(np.array(state.best_x))}
        if es is not None:
            shapes["favourite"] = self.encoding.decode(es.result.xfavorite)
            self._write_xml(shapes["favourite"], "favourite", "pycma's mean")
        outs: dict[str, list] = {k: [] for k in shapes}
        if self.settings.summary_trials > 0:
            if self.summary_evaluator:  # the search's workers give their cores (a cluster's CPUs) to the summary's
                self.evaluator.close(keep_cluster=True)
            evaluator = self.summary_evaluator() if self.summary_evaluator else self.evaluator
            try:
                for name, behaviour in shapes.items():
                    log.info("summary: %d fresh noisy trials of %s", self.settings.summary_trials,
                             "the best candidate" if name == "best" else "pycma's mean (the favourite)")
                    outs[name] = evaluate_behaviour(evaluator, behaviour, self.settings.summary_trials,
                                                    self.settings.seed + 10_000, progress=f"summary, {name}")
            finally:
                if evaluator is not self.evaluator:
                    evaluator.close()
        mean = {k: _mean_fitness(v) for k, v in outs.items()}
        if self.settings.summary_trials == 0:  # nothing judged them: the best candidate sampled is the result
            log.info("optimiser.summary_trials=0: the result is the best candidate sampled, judged by no fresh trial")
        chosen = max(shapes, key=lambda k: -math.inf if mean[k] is None else mean[k])
        self._write_xml(shapes[chosen], "result", f"the run's result ({chosen})")
        if self.watcher is not None:  # as the summary's first fresh trial was played
            self.watcher.result(shapes[chosen], trial_seed(self.settings.seed + 10_000, 0, 0, 0))
        summary = summarise_trials(self.task_settings, outs[chosen], state, stop)
        if self.settings.summary_trials == 0:
            summary = replace(summary, figures=dict(summary.figures, unjudged="optimiser.summary_trials=0"))
        tasks.kind(self.task_settings).plot(self.out / "summary_trials.png", outs[chosen], f"{self._title()}, result ({chosen})")
        figures = dict(summary.figures, result=chosen, result_fitness_mean=mean[chosen])
        for name in shapes:
            if name != chosen:
                figures[f"{name}_figures"] = dict(tasks.summarise(self.task_settings, outs[name]), fitness_mean=mean[name])
        summary = replace(summary, figures=figures)
        write_json(self.out / "summary.json", summary.record())
        return summary

    @property
    def cma_prefix(self) -> str:
        return str(self.out / "outcmaes") + "/"

    def _title(self) -> str:
        return f"{self.skill}, CMA-ES, {self.out.name}"

    def _write_xml(self, behaviour: SlotBehaviour, stem: str, what: str) -> None:
        recorded = {**self.recorded, **{f"sim.{k}": repr(v) for k, v in behaviour.gains.items()},  # searched gains: its world's
                    **{f"task.switch_{k}": repr(v) for k, v in behaviour.switch.items()}}  # and a walk-in's switch
        named = replace(behaviour, name=stem, description=f"nao-lab CMA-ES {self.skill}: {what}", recorded=recorded)
        xml_io.save(named, self.out / f"{stem}.xml", self.robot, "dissertation")
        if xml_io.writes_fcp(self.robot, named):  # FC Portugal's numeric format has only the NAO's joints (and slots)
            xml_io.save(named, self.out / f"{stem}_fcp.xml", self.robot, "fcp")


OWN_OPTIONS = {"popsize": "optimiser.popsize", "seed": "optimiser.seed", "bounds": "the encoding's unit box",
               "verbose": "nao-lab's log"}  # pycma options nao-lab sets itself


def check_options(s: CmaSettings) -> None:
    """``optimiser.options`` are pycma's, and not those nao-lab sets itself; one line otherwise."""
    if not s.options:
        return
    known = _cma().CMAOptions()
    for name in s.options:
        if name in OWN_OPTIONS:
            raise NaoLabError(f"optimiser.options.{name}: set by {OWN_OPTIONS[name]}, not as a pycma option")
        if name not in known:
            near = difflib.get_close_matches(name, list(known), n=3)
            raise NaoLabError(f"optimiser.options.{name}: not a pycma option"
                              + (f" (did you mean {', '.join(near)}?)" if near else " (cma.CMAOptions() lists them)"))


def _new_strategy(x0, s: CmaSettings):
    """pycma's strategy for ``s``; options it refuses are one line."""
    check_options(s)
    cma = _cma()
    opts = {"popsize": s.popsize, "seed": s.seed, "bounds": [0.0, 1.0], "verbose": -9, **s.options}
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", UserWarning)  # pycma warns, then goes on, on a value it cannot use
            return cma.CMAEvolutionStrategy(x0, s.sigma0, opts)
    except Exception as err:
        first = str(err).strip().splitlines()
        raise NaoLabError(f"optimiser.options={dict(s.options)}: pycma refuses them ({type(err).__name__}"
                          f"{': ' + first[0][:200] if first else ''})") from None


def _truncate_cma_log(prefix: Path, generation: int) -> None:
    """Drop pycma's data rows past the checkpoint (written before an interruption), as the CSV's."""
    for path in prefix.glob("*.dat"):
        lines = path.read_text().splitlines(keepends=True)
        kept = [ln for ln in lines if ln.startswith("%") or not ln.split()
                or not ln.split()[0].isdigit() or int(ln.split()[0]) <= generation]
        if len(kept) != len(lines):
            path.write_text("".join(kept))


def _mean_fitness(outs: list) -> float | None:
    """Mean fitness over the trials that have one (None: no trial, or none finite)."""
    finite = [o.fitness for o in outs if math.isfinite(o.fitness)]
    return float(np.mean(finite)) if finite else None


def evaluate_behaviour(evaluator: Evaluator, behaviour: SlotBehaviour, trials: int, seed: int,
                       progress: str | None = "trials") -> list:
    jobs = [EvalJob(behaviour, trial_seed(seed, 0, 0, t)) for t in range(trials)]
    return evaluator.evaluate(jobs, progress=progress)


def summarise_trials(task_settings, outs: list, state: _State | None = None, stop: str = "") -> RunSummary:
    n = len(outs)
    return RunSummary(
        figures=tasks.summarise(task_settings, outs),
        first_success_generation=state.first_success_generation if state else None,
        best_generation=state.best_generation if state else None,
        total_generations=state.generation if state else 0,
        evaluations=state.evaluations if state else n,
        best_fitness=state.best_fitness if state else _or_nan(finite_mean([o.fitness for o in outs])),
        wall_time=state.wall_time if state else 0.0,
        stop=stop,
    )


def _or_nan(value: float | None) -> float:
    return float("nan") if value is None else value


def _progress(s: CmaSettings, start: _State):
    """A one-line progress bar (tqdm) over the budget: the share spent of whichever limit
    (generations or wall time) is nearer, so its ETA is the run's; generation, best fitness and
    success rate beside it."""
    bar = Bar(total=1000, unit="", dynamic_ncols=True, leave=True,
               bar_format="{l_bar}{bar}| {elapsed}<{remaining} {postfix}")

    def spent(state: _State) -> int:
        share = state.generation / s.max_generations if s.max_generations else 1.0
        if s.max_wall_time:
            share = max(share, state.wall_time / s.max_wall_time)
        return min(1000, round(1000 * share))

    bar.update(spent(start))

    def update(state: _State, done: bool = False) -> None:
        bar.update((1000 if done else spent(state)) - bar.n)
        bar.set_postfix(gen=state.generation, best=f"{state.best_fitness:.3f}", success=f"{state.last_success_rate:.0%}",
                        first_success=state.first_success_generation)

    update.close = bar.close
    return update
