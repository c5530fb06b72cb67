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
from nao_lab.config import project_path, settings, task_schema, to_attribute
from nao_lab.errors import NaoLabError
from nao_lab.experiment import Parts, build_parts
from nao_lab.optimisers.cma_es import CmaRun, check_options, evaluate_behaviour, summarise_trials, trial_seed
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import EvalJob, WorldSpec, machine_cores, make_evaluator
from nao_lab.optimisers.watch import EpisodeFilm, RunWatcher
from nao_lab.recorders.rerun import RerunSettings, close_stream, open_stream, send_blueprint
from nao_lab.plots import plot_distribution
from nao_lab.records import write_json
from nao_lab.replay import apply_recorded, check_own_run, command_line, recorded_settings, restore_run_config
from nao_lab.sim.poses import named_joint_angles
from nao_lab.sim.simulator import NOISE_KEYS
from nao_lab.tasks.kick import target_grid

log = logging.getLogger("nao_lab")
SKILL = {"getup": "get-up", "kick": "kick", "targeted_kick": "targeted kick"}


def world_spec(cfg: DictConfig, parts: Parts, evaluation: bool = False, neural: bool = False,
               observe_action: bool = False) -> WorldSpec:
    """What every worker builds its world and task from (``neural``: a policy's environment); the
    config's mistakes are found here, in one line, before any world is built."""
    server = parts.server
    if evaluation:  # the evaluation noise replaces the search's
        e = settings(cfg.evaluate)
        server = replace(server, beam_noise_xy=e.beam_noise_xy, beam_noise_angle=e.beam_noise_angle,
                         noise_joint=e.noise_joint, noise_command=e.noise_command)
    task, reward = settings(cfg.task), settings(cfg.reward)
    try:
        tasks.check(task, reward, parts.robot, neural)
    except ValueError as err:
        raise NaoLabError(str(err)) from None
    return WorldSpec(parts.robot.type_id, parts.sim, parts.referee, server, task, reward, neural, observe_action)


def make_encoding(b, robot, task, init) -> SlotEncoding:
    """The search space of ``b`` (``BehaviourSettings``) for ``task``, around ``init`` if given."""
    # the pose a behaviour starts from, where the task knows it (a kick's stance; not a fall)
    stance = getattr(task, "stance", None)
    start = None if stance is None else dict(zip(robot.joint_names, np.degrees(named_joint_angles(robot, stance))))
    try:
        return SlotEncoding(robot, b.slots, b.symmetric, init, b.search_radius, b.delta_min, b.delta_max,
                            search_all=b.search_all_joints, start=start, profile=b.profile)
    except ValueError as err:
        raise NaoLabError(str(err)) from None


def worker_count(n: int, key: str) -> int:
    """Worker processes for ``key`` (0: every core this job may use). In a grid the cores are
    shared (``job_cores``): 0 takes this job's share, and an explicit count beyond it, which would
    make jobs x workers exceed the cores, is refused in one line."""
    cores, share, why = machine_cores(), *job_cores()
    if share is None:
        return n if n > 0 else cores
    if n == 0:
        return share
    if n > share:
        raise NaoLabError(f"{key}={n} in each of {why} needs {n} cores a job, {share} each here: set {key}=0 "
                          "(each job takes its share) or run fewer jobs at once")
    return n


def job_cores() -> tuple[int | None, str]:
    """(cores this grid job may use, why), or (None, "") outside a grid. Joblib's local jobs share
    the machine (``hydra.launcher.n_jobs`` at once); a Ray launcher's job has the CPUs it asked
    for (``hydra.launcher.ray.remote.num_cpus``, Ray's default 1); a submitit job (Slurm, local)
    its ``cpus_per_task``."""
    try:
        from hydra.core.hydra_config import HydraConfig
        from hydra.types import RunMode

        hc = HydraConfig.get()
    except ValueError:  # not under Hydra (tests, the bench)
        return None, ""
    if hc.mode != RunMode.MULTIRUN:
        return None, ""
    target, cores = str(hc.launcher.get("_target_", "")), machine_cores()
    if "joblib" in target:
        n = int(hc.launcher.get("n_jobs", -1))
        jobs = n if n > 0 else max(1, cores + 1 + n)  # joblib: -1 is every core, -2 all but one
        if jobs > cores:
            raise NaoLabError(f"hydra.launcher.n_jobs={jobs} runs more jobs at once than the {cores} cores here: "
                              f"set hydra.launcher.n_jobs<={cores}")
        return max(1, cores // jobs), f"{jobs} parallel jobs (hydra.launcher.n_jobs)"
    if "ray" in target:
        remote = hc.launcher.get("ray", {}).get("remote", {}) or {}
        return max(1, int(remote.get("num_cpus", 1))), "the Ray launcher's jobs (hydra.launcher.ray.remote.num_cpus)"
    if "submitit" in target and hc.launcher.get("cpus_per_task"):  # Slurm, or submitit's local jobs side by side
        return int(hc.launcher.cpus_per_task), "the submitit launcher's jobs (hydra.launcher.cpus_per_task)"
    return None, ""  # the basic launcher runs one job at a time


def _noisy(server, task=None) -> bool:
    """Do a candidate's trials differ? (server noise, a kick's ball noise, a drawn target)"""
    if task is not None and (getattr(task, "ball_noise", 0) > 0 or (getattr(task, "targeted", False) and task.target is None)):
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
    if cfg.optimiser.name == "ppo" or (cfg.resume and (Path(cfg.resume) / "checkpoint.pt").exists()):
        from nao_lab.training import train_policy

        return train_policy(cfg, out_dir)
    checkpoint = None
    if cfg.resume:  # the run's own config, the budget from this command line
        out_dir = Path(cfg.resume)
        checkpoint = CmaRun.load_checkpoint(out_dir)
        check_own_run(out_dir, checkpoint.get("config", ""), "checkpoint.pkl")
        cfg = restore_run_config(cfg, checkpoint.get("config", ""), cfg.resume, command_line())
    o, b = settings(cfg.optimiser), settings(cfg.behaviour)
    check_options(o)
    parts = build_parts(cfg)
    robot = parts.robot
    spec, eval_spec = world_spec(cfg, parts), world_spec(cfg, parts, evaluation=True)
    init = _initial_behaviour(b, robot, out_dir, checkpoint is not None, str(cfg.task.name)) if b.init_file else None
    encoding = make_encoding(b, robot, spec.task, init)
    # Ray's workers are the cluster's CPUs (0: all of them); a local pool's are this job's cores
    workers = o.workers if o.evaluator == "ray" else worker_count(o.workers, "optimiser.workers")
    log.info("optimising %s (%s) with %s: %d parameters, popsize %d, %d worker(s); results in %s",
             cfg.task.name, cfg.reward.name, o.name, encoding.dimension, o.popsize, workers, out_dir)
    run = CmaRun(encoding, None, o, out_dir, robot, deterministic=not _noisy(spec.server, spec.task),
                 config_yaml=OmegaConf.to_yaml(cfg),
                 summary_evaluator=lambda: make_evaluator(eval_spec, workers, o.evaluator, o.ray_address),
                 task_settings=spec.task, skill=SKILL[cfg.task.name], recorded=recorded_settings(cfg))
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
             figures_line(summary.figures), summary.first_success_generation, summary.best_generation,
             summary.total_generations)
    log.info("results in %s: the %s to use is %s (also %s); generations.csv, summary.json, best.xml, favourite.xml, "
             "checkpoint.pkl", out_dir, SKILL[cfg.task.name], out_dir / "result.xml", out_dir / "result_fcp.xml")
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
    init = xml_io.load(path, robot)
    made_for = init.recorded.get("task.name")
    if made_for and task_schema(made_for) is not task_schema(task_name):  # a kick's slots do not start a get-up
        raise NaoLabError(f"behaviour.init_file={b.init_file} was made for task.name={made_for}; this run's task is "
                          f"{task_name}: start from a {task_name} behaviour, or behaviour.init_file=null")
    if init.recorded.get("behaviour.profile", b.profile) != b.profile:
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


def _played(cfg: DictConfig, mode: str):
    """(cfg with ``behaviour.file``'s recorded settings applied, its parts, the behaviour, what it records)."""
    b = settings(cfg.behaviour)
    if not b.file:
        raise NaoLabError(f"mode={mode} needs behaviour.file=<xml> (either format)")
    world_spec(cfg, build_parts(cfg), evaluation=True)  # the config's mistakes first, then the file's
    path = project_path(b.file)
    recorded = xml_io.recorded(path)
    cfg = apply_recorded(cfg, recorded, str(b.file), command_line())
    parts = build_parts(cfg)
    behaviour = replace(xml_io.load(path, parts.robot), profile=settings(cfg.behaviour).profile)
    return cfg, parts, behaviour, recorded


def _played_spec(cfg: DictConfig, mode: str, with_recorded: bool = False):
    """(cfg as played, the evaluation's world, the behaviour[, what its file records]) for
    ``behaviour.file`` (slots) or ``behaviour.checkpoint`` (``behaviour=neural``: its own world)."""
    if cfg.behaviour.name == "neural":
        from nao_lab.training import played_policy

        cfg, parts, behaviour, recorded = played_policy(cfg)
        spec = world_spec(cfg, parts, evaluation=True, neural=True, observe_action=behaviour.observe_action)
    else:
        cfg, parts, behaviour, recorded = _played(cfg, mode)
        spec = world_spec(cfg, parts, evaluation=True)
    return (cfg, spec, behaviour, recorded) if with_recorded else (cfg, spec, behaviour)


def judge(cfg: DictConfig) -> Judged:
    """Play ``behaviour.file`` (or a policy, ``behaviour=neural``) in ``evaluate.trials`` noisy
    trials as mode=evaluate does."""
    cfg, spec, behaviour, recorded = _played_spec(cfg, "evaluate", with_recorded=True)
    e = settings(cfg.evaluate)
    evaluator = make_evaluator(spec, worker_count(e.workers, "evaluate.workers"))
    try:
        outs = play_trials(evaluator, behaviour, spec.task, e.trials, e.seed, e.target_grid)
    finally:
        evaluator.close()
    return Judged(cfg, spec, spec.robot_type, recorded, outs, summarise_trials(spec.task, outs).figures)


def play_trials(evaluator, behaviour, task, trials: int, seed: int, grid: tuple[int, int]) -> list:
    """``trials`` noisy trials of ``behaviour`` (slots or a policy), seeds from ``seed``; a targeted
    kick plays a fixed grid of targets (``evaluate.target_grid``), each as often."""
    if getattr(task, "targeted", False):
        cells = target_grid(task.target_box, *grid)
        reps = max(1, -(-trials // len(cells)))
        jobs = [EvalJob(behaviour, trial_seed(seed, 0, 0, k), target=t) for k, t in enumerate(cells * reps)]
        return evaluator.evaluate(jobs, progress="trials")
    return evaluate_behaviour(evaluator, behaviour, trials, seed)


def evaluate_skill(cfg: DictConfig, out_dir: Path) -> float:
    j = judge(cfg)
    cfg, spec, outs, figures = j.cfg, j.spec, j.outs, j.figures
    b = settings(cfg.behaviour)
    neural = cfg.behaviour.name == "neural"
    played = {k: to_attribute(OmegaConf.select(cfg, k))
              for k in ((() if neural else ("behaviour.profile",)) + tuple(recorded_settings(cfg)))}
    source = str(b.checkpoint if neural else b.file)
    result = {"behaviour": source, "robot_type": j.robot_type, **figures,
              "fitness_mean": float(np.nanmean([o.fitness for o in outs])) if outs else None,
              "played_with": played, "task": asdict(spec.task), "reward": asdict(spec.reward),
              "referee": asdict(spec.referee), "server": asdict(spec.server)}
    write_json(out_dir / "evaluation.json", result)
    plot_distribution(out_dir / "evaluation.png", outs, Path(source).name)
    log.info("%s: %s", source, figures_line(figures))
    log.info("results in %s", out_dir / "evaluation.json")
    return figures.get("success_rate", figures.get("distance_mean"))


def replay_skill(cfg: DictConfig, out_dir: Path) -> float:
    """mode=replay: play ``behaviour.file`` ``replay.episodes`` times (seeds as evaluate's trials)
    and record each (``recorder``; Rerun's defaults if it is none); ``replay.json`` holds the outcomes."""
    r, e = settings(cfg.replay), settings(cfg.evaluate)
    recorder = settings(cfg.recorder)
    if not isinstance(recorder, RerunSettings):
        log.info("mode=replay records with recorder=rerun's defaults (recorder=%s records nothing)", recorder.name)
        recorder = RerunSettings()
    cfg, spec, behaviour = _played_spec(cfg, "replay")
    if not r.noise:  # the behaviour as designed: no server noise, the ball where the task puts it
        spec = replace(spec, server=replace(spec.server, **{k: 0.0 for k in NOISE_KEYS}),
                       task=replace(spec.task, ball_noise=0.0) if hasattr(spec.task, "ball_noise") else spec.task)
    source = str(cfg.behaviour.checkpoint if cfg.behaviour.name == "neural" else cfg.behaviour.file)
    rec = open_stream(recorder, out_dir, f"replay {Path(source).name}")
    film = EpisodeFilm(rec, spec, recorder.joints)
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
    log.info("%s: %s", source, figures_line(figures))
    log.info("results in %s (replay.json%s)", out_dir,
             f", {recorder.file}" if recorder.mode == "save" else f"; sent to the viewer ({recorder.mode})")
    return figures.get("success_rate", figures.get("distance_mean"))


def figures_line(f: dict) -> str:
    """One log line of a task's figures."""
    if not f.get("trials"):
        return f"no fresh trial judged it ({f.get('unjudged', 'no trial')})"
    if "success_rate" in f:  # get-up
        lo, hi = f["success_ci95"]
        dur = f"{f['duration_mean']:.3f} s" if f["duration_mean"] else "-"
        return (f"success {100 * f['success_rate']:.1f}% (95% CI {100 * lo:.1f}-{100 * hi:.1f}%) over {f['trials']} trials, "
                f"mean time to stand {dur}, fouls {f['fouls_mean']:.3f} per trial "
                f"({f['fouls_mean_stood'] or 0:.3f} in the trials that stood), "
                f"deepest self-penetration {f['penetration_max_mm']:.1f} mm beyond resting overlap")
    if f.get("distance_mean") is None:
        return f"no trial finished ({f['trials']} trials)"
    line = (f"distance {f['distance_mean']:.2f} m (best {f['distance_best']:.2f}, SEM {f['distance_sem']:.2f}), "
            f"lateral {f['lateral_mean']:.2f} m, direction {f['direction_mean_deg']:+.1f} deg, falls {100 * f['fall_rate']:.0f}%, "
            f"fouls {f['fouls_mean']:.2f} per trial (deepest {f['penetration_max_mm']:.1f} mm), mean largest tilt "
            f"{f['sway_mean_deg']:.0f} deg, first touch in slot {f['touch_slot_counts']} over {f['trials']} trials")
    if "error_mean" in f:
        line += f"; target error mean {f['error_mean']:.2f} m, median {f['error_median']:.2f} m"
    return line
