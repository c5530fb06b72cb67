"""The optimisation and evaluation modes: config -> encoding, evaluator, optimiser -> records."""

from __future__ import annotations

import contextlib
import logging
import shutil
import signal
import threading
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from nao_lab import tasks
from nao_lab.behaviours import xml_io
from nao_lab.config import settings, task_schema, to_attribute
from nao_lab.errors import NaoLabError
from nao_lab.paths import project_path
from nao_lab.optimisers.cma_es import CmaRun, check_options, summarise_trials, trial_seed
from nao_lab.behaviours.gait import NAMES as GAIT_PARAMS, GaitEncoding, check_robot as check_gait_robot
from nao_lab.behaviours.settings import GaitBehaviourSettings
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import EvalJob, WorldSpec
from nao_lab.optimisers.watch import EpisodeFilm, RunWatcher
from nao_lab.recorders.rerun import RerunSettings, close_stream, open_stream, send_blueprint
from nao_lab.records import write_json
from nao_lab.played import played_world
from nao_lab.worlds import build_parts, evaluator_workers, make_evaluator, play_trials, world_spec, worker_count
from nao_lab.replay import check_own_run, command_line, recorded_settings, restore_run_config
from nao_lab.sim.poses import named_joint_angles
from nao_lab.sim.simulator import NOISE_KEYS
from nao_lab.stats import finite_mean

log = logging.getLogger("nao_lab")
def make_encoding(b, robot, task, init, sim=None) -> SlotEncoding | GaitEncoding:
    """The search space of ``b`` (``BehaviourSettings``, or a gait's) for ``task``, around ``init``
    if given; ``sim``: the engine's settings, whose ``GAINS`` a behaviour may bring (``behaviour.gains``)."""
    if isinstance(b, GaitBehaviourSettings):
        try:
            check_gait_robot(robot)
            return GaitEncoding(init, tuple(b.searched) or GAIT_PARAMS, b.search_radius)
        except ValueError as err:
            raise NaoLabError(str(err)) from None
    gains = getattr(type(sim), "GAINS", ())
    unknown = sorted(set(b.gains or ()) - set(gains))
    if unknown:
        takes = f"this engine's are {', '.join(gains)}" if gains else "this engine takes none from a behaviour (the league's does)"
        raise NaoLabError(f"behaviour.gains.{unknown[0]}: no such gain: {takes}")
    # the pose a behaviour starts from, where the task knows it (a kick's stance; not a fall)
    stance = task.behaviour_pose
    start = None if stance is None else dict(zip(robot.joint_names, np.degrees(named_joint_angles(robot, stance))))
    try:
        if b.switch and getattr(task, "approach", None) != "walk":
            raise NaoLabError("behaviour.switch searches a walk-in kick's switch: it needs task=kick task.approach=walk")
        return SlotEncoding(robot, b.slots, b.symmetric, init, b.search_radius, b.delta_min, b.delta_max,
                            search_all=b.search_all_joints, start=start, profile=b.profile,
                            gains={k: tuple(v) for k, v in (b.gains or {}).items()},
                            switch={k: tuple(v) for k, v in (b.switch or {}).items()})
    except ValueError as err:
        raise NaoLabError(str(err)) from None


def _noisy(server, task=None) -> bool:
    """Do a candidate's trials differ? (server noise, a kick's ball noise, a drawn target)"""
    if task is not None and task.draws:
        return True
    # foot-force noise alone leaves every trial the same: no task reads the foot sensors
    return any(getattr(server, k) > 0 for k in NOISE_KEYS if k != "noise_frp")


@contextlib.contextmanager
def _interrupts():
    """SIGTERM (``kill``, a scheduler's stop) and SIGINT interrupt a run as Ctrl-C does: checkpoint,
    then exit. SIGINT too, because a shell starts a background job with SIGINT ignored."""
    if threading.current_thread() is not threading.main_thread():  # signals are the main thread's
        yield
        return

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    old = {sig: signal.signal(sig, interrupt) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in old.items():
            signal.signal(sig, handler)


def optimise_skill(cfg: DictConfig, out_dir: Path) -> float:
    checkpoint = None
    if cfg.resume:  # the run's own config, the budget from this command line
        out_dir = Path(cfg.resume)
        checkpoint = CmaRun.load_checkpoint(out_dir)
        check_own_run(out_dir, checkpoint.get("config", ""), "checkpoint.pkl")
        cfg = restore_run_config(cfg, checkpoint.get("config", ""), cfg.resume, command_line())
    o, b = settings(cfg.optimiser), settings(cfg.behaviour)
    tasks.check_plays(str(cfg.task.name), b.name)
    check_options(o)
    parts = build_parts(cfg)
    robot = parts.robot
    spec, eval_spec = world_spec(cfg, parts), world_spec(cfg, parts, evaluation=True)
    init = _initial_behaviour(b, robot, out_dir, checkpoint is not None, str(cfg.task.name)) if b.init_file else None
    encoding = make_encoding(b, robot, spec.task, init, parts.sim)
    workers = evaluator_workers(o.workers, "optimiser.workers", o.evaluator)
    log.info("optimising %s (%s) with %s: %d parameters, popsize %d, %d worker(s); results in %s",
             cfg.task.name, cfg.reward.name, o.name, encoding.dimension, o.popsize, workers, out_dir)
    run = CmaRun(encoding, None, o, out_dir, robot, deterministic=not _noisy(spec.server, spec.task),
                 config_yaml=OmegaConf.to_yaml(cfg),
                 summary_evaluator=lambda: make_evaluator(eval_spec, workers, o.evaluator, o.ray_address),
                 task_settings=spec.task, skill=tasks.kind(spec.task).title, recorded=recorded_settings(cfg))
    recorder = settings(cfg.recorder)
    if checkpoint is not None:
        run.check_checkpoint(checkpoint)
        if getattr(checkpoint["state"], "finished", False):
            stop = run.stop_reason(checkpoint)
            if stop:  # its budget (or pycma) still says stop
                summary = run.finished_summary(checkpoint)
                log.info("resume=%s: the run finished (%s) after generation %d; nothing to run. Its results are in %s",
                         out_dir, stop, summary.total_generations, out_dir)
                return _objective(summary)
            log.info("resume=%s: the run had finished (%s); going on with the larger budget", out_dir,
                     checkpoint["state"].stop)
    try:
        with _interrupts():  # from the workers' start: a Ctrl-C or kill at any phase ends the run cleanly
            if isinstance(recorder, RerunSettings):
                run.watcher = RunWatcher(recorder, spec, eval_spec, out_dir, f"{cfg.task.name} {o.name} {out_dir.name}",
                                         resumed=checkpoint is not None)
            run.evaluator = make_evaluator(spec, workers, o.evaluator, o.ray_address)
            try:
                summary = run.run(checkpoint)
            finally:
                run.evaluator.close()
                if run.watcher is not None:
                    run.watcher.close()
    except KeyboardInterrupt:  # the run has written its checkpoint and said how to resume
        if not (out_dir / "checkpoint.pkl").exists():
            log.warning("interrupted before the first checkpoint: nothing to resume in %s", out_dir)
        raise SystemExit(130) from None
    log.info("result (%s): %s; first success at generation %s, best at %s of %d", summary.figures.get("result"),
             tasks.describe(spec.task, summary.figures), summary.first_success_generation, summary.best_generation,
             summary.total_generations)
    fcp = out_dir / "result_fcp.xml"  # FC Portugal's format: a NAO's only
    log.info("results in %s: the %s to use is %s%s; generations.csv, summary.json, best.xml, favourite.xml, "
             "checkpoint.pkl", out_dir, tasks.kind(spec.task).title, out_dir / "result.xml",
             f" (also {fcp})" if fcp.exists() else "")
    return _objective(summary)


def _objective(summary) -> float:
    """A sweep's objective: the result's mean fitness over its fresh trials (not the noisy search's
    best); the search's best only when no fresh trial judged it (optimiser.summary_trials=0)."""
    fresh = summary.figures.get("result_fitness_mean")
    return float(fresh) if fresh is not None else float(summary.best_fitness)


def _initial_behaviour(b, robot, out_dir: Path, resumed: bool, task_name: str):
    """The search's initial behaviour. A run keeps the file it started from (``init.xml``): a
    resume reads that copy, not the file as it may have changed since."""
    kept = out_dir / "init.xml"
    path = kept if resumed and kept.exists() else project_path(b.init_file)
    gait = isinstance(b, GaitBehaviourSettings)
    init = xml_io.load_gait(path) if gait else xml_io.load(path, robot)
    made_for = init.recorded.get("task.name")
    if made_for and task_schema(made_for) is not task_schema(task_name):  # a kick's slots do not start a get-up
        raise NaoLabError(f"behaviour.init_file={b.init_file} was made for task.name={made_for}; this run's task is "
                          f"{task_name}: start from a {task_name} behaviour, or behaviour.init_file=null")
    if not gait and init.recorded.get("behaviour.profile", b.profile) != b.profile:
        log.warning("%s was made with behaviour.profile=%s; searched with %s", b.init_file,
                    init.recorded["behaviour.profile"], b.profile)
    if not resumed:
        try:
            out_dir.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, kept)
        except OSError as err:
            raise NaoLabError(f"{kept}: cannot keep a copy of the initial behaviour ({err.strerror})") from None
    return init


@dataclass(frozen=True)
class Judged:
    """mode=evaluate's trials of a behaviour file, before anything is written."""

    cfg: DictConfig  # the config played (the file's recorded settings applied)
    spec: WorldSpec
    robot_type: int
    recorded: dict
    outs: list
    figures: dict


def judge(cfg: DictConfig) -> Judged:
    """Play ``behaviour.file`` (or a policy, ``behaviour=neural``) in ``evaluate.trials`` noisy
    trials as mode=evaluate does."""
    cfg, spec, behaviour, recorded = played_world(cfg, "evaluate", with_recorded=True)
    e = settings(cfg.evaluate)
    evaluator = make_evaluator(spec, worker_count(e.workers, "evaluate.workers"))
    try:
        outs = play_trials(evaluator, behaviour, spec.task, e.trials, e.seed, e.target_grid)
    finally:
        evaluator.close()
    return Judged(cfg, spec, spec.robot_type, recorded, outs, summarise_trials(spec.task, outs).figures)


def evaluate_skill(cfg: DictConfig, out_dir: Path) -> float:
    j = judge(cfg)
    cfg, spec, outs, figures = j.cfg, j.spec, j.outs, j.figures
    b = settings(cfg.behaviour)
    played = {k: to_attribute(OmegaConf.select(cfg, k)) for k in (b.PLAYED_WITH + tuple(recorded_settings(cfg)))}
    source = str(b.source)
    result = {"behaviour": source, "robot_type": j.robot_type, **figures,
              "fitness_mean": finite_mean([o.fitness for o in outs]),
              "played_with": played, "task": asdict(spec.task), "reward": asdict(spec.reward),
              "referee": asdict(spec.referee), "server": asdict(spec.server)}
    write_json(out_dir / "evaluation.json", result)
    tasks.kind(spec.task).plot(out_dir / "evaluation.png", outs, Path(source).name)
    log.info("%s: %s", source, tasks.describe(spec.task, figures))
    log.info("results in %s", out_dir / "evaluation.json")
    return figures.get(tasks.kind(spec.task).headline)


def replay_skill(cfg: DictConfig, out_dir: Path) -> float:
    """mode=replay: play ``behaviour.file`` ``replay.episodes`` times (seeds as evaluate's trials)
    and record each (``recorder``; Rerun's defaults if it is none); ``replay.json`` holds the outcomes."""
    r, e = settings(cfg.replay), settings(cfg.evaluate)
    recorder = settings(cfg.recorder)
    if not isinstance(recorder, RerunSettings):
        log.info("mode=replay records with recorder=rerun's defaults (recorder=%s records nothing)", recorder.name)
        recorder = RerunSettings()
    cfg, spec, behaviour = played_world(cfg, "replay")
    if not r.noise:  # the behaviour as designed: no server noise, the ball where the task puts it
        spec = replace(spec, server=replace(spec.server, **{k: 0.0 for k in NOISE_KEYS}),
                       task=spec.task.noiseless())
    source = str(settings(cfg.behaviour).source)
    rec = open_stream(recorder, out_dir, f"replay {Path(source).name}")
    film = EpisodeFilm(rec, spec, recorder.joints, plots=out_dir)  # and each episode's top view (<label>_support.png)
    outs = []
    try:
        for k in range(r.episodes):
            outs.append(film.play(EvalJob(behaviour, trial_seed(e.seed, 0, 0, k)), f"replay_{k}"))
        send_blueprint(rec, film.labels, False)
    finally:
        film.close()
        close_stream(rec, recorder.flush_timeout)
    figures = summarise_trials(spec.task, outs).figures
    write_json(out_dir / "replay.json", {"behaviour": source, "noise": r.noise, "episodes": film.labels,
                                         "outcomes": [asdict(o) for o in outs], **figures})
    log.info("%s: %s", source, tasks.describe(spec.task, figures))
    log.info("results in %s (replay.json%s)", out_dir,
             f", {recorder.file}" if recorder.mode == "save" else f"; sent to the viewer ({recorder.mode})")
    return figures.get(tasks.kind(spec.task).headline)


