"""The optimisation and evaluation modes: config -> encoding, evaluator, optimiser -> records."""

from __future__ import annotations

import contextlib
import json
import logging
import os
import signal
import threading
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from nao_lab.behaviours import xml_io
from nao_lab.errors import NaoLabError
from nao_lab.optimisers.cma_es import CmaRun, CmaSettings, evaluate_behaviour, summarise_trials, trial_seed
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import EvalJob, WorldSpec, make_evaluator
from nao_lab.sim.poses import named_joint_angles
from nao_lab.tasks import TASKS
from nao_lab.tasks.getup import GetUpSettings
from nao_lab.tasks.kick import KickSettings, check_placement, target_grid

log = logging.getLogger("nao_lab")
OPTIMISERS = ("cma",)
SKILL = {"getup": "get-up", "kick": "kick", "targeted_kick": "targeted kick"}


def task_settings(cfg: DictConfig) -> GetUpSettings | KickSettings:
    name = cfg.task.name
    if name not in TASKS:
        raise NaoLabError(f"task={name!r} is not a task: choose one of {', '.join(TASKS)}")
    fields = {k: v for k, v in OmegaConf.to_container(cfg.task).items() if k != "name"}
    if name == "getup":
        if "gamma" not in cfg.reward:
            raise NaoLabError(f"reward={cfg.reward.name} is not a get-up reward (conf/reward/getup_*.yaml)")
        return GetUpSettings(**fields, reward=cfg.reward.name, gamma=cfg.reward.gamma, profile=cfg.behaviour.profile)
    for key in ("robot_position", "field_size", "ball_offset", "target_box", "target"):
        if fields.get(key) is not None:
            fields[key] = tuple(fields[key])
    return KickSettings(**fields, targeted=name == "targeted_kick", reward=cfg.reward.name, profile=cfg.behaviour.profile)


def world_spec(cfg: DictConfig, parts, evaluation: bool = False) -> WorldSpec:
    server = parts.server
    if evaluation:  # the evaluation noise replaces the search's
        e = cfg.evaluate
        server = replace(server, beam_noise_xy=e.beam_noise_xy, beam_noise_angle=e.beam_noise_angle,
                         noise_joint=e.noise_joint, noise_command=e.noise_command)
    task = task_settings(cfg)
    if isinstance(task, KickSettings):
        check_placement(parts.robot, task)  # before any world is built: one line, no traceback
    return WorldSpec(parts.robot.type_id, parts.sim, parts.referee, server, task)


def _workers(n: int) -> int:
    return n if n > 0 else (os.cpu_count() or 1)


def _noisy(server, task=None) -> bool:
    """Do a candidate's trials differ? (server noise, a kick's ball noise, a drawn target)"""
    if task is not None and (getattr(task, "ball_noise", 0) > 0 or (getattr(task, "targeted", False) and task.target is None)):
        return True
    return any(getattr(server, k) > 0 for k in ("beam_noise_xy", "beam_noise_angle", "noise_joint", "noise_gyro",
                                                 "noise_acc", "noise_command"))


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


def optimise_skill(cfg: DictConfig, parts, out_dir: Path) -> float:
    o = cfg.optimiser
    if o.name not in OPTIMISERS:
        raise NaoLabError(f"optimiser={o.name!r} is not available yet: choose one of {', '.join(OPTIMISERS)}")
    robot = parts.robot
    b = cfg.behaviour
    init = xml_io.load(b.init_file, robot) if b.init_file else None
    spec, eval_spec = world_spec(cfg, parts), world_spec(cfg, parts, evaluation=True)
    # the pose a behaviour starts from, where the task knows it (a kick's stance; not a fall)
    stance = getattr(spec.task, "stance", None)
    start = None if stance is None else dict(zip(robot.joint_names, np.degrees(named_joint_angles(robot, stance))))
    encoding = SlotEncoding(robot, b.slots, b.symmetric, init, b.search_radius, b.delta_min, b.delta_max,
                            search_all=b.search_all_joints, start=start)
    settings = CmaSettings(popsize=o.popsize, sigma0=o.sigma0, seed=o.seed, max_generations=o.max_generations,
                           max_wall_time=o.max_wall_time, target_fitness=o.target_fitness, trials=o.trials,
                           checkpoint_every=o.checkpoint_every, summary_trials=o.summary_trials,
                           options=OmegaConf.to_container(o.options))
    checkpoint = None
    if cfg.resume:
        out_dir = Path(cfg.resume)
        checkpoint = CmaRun.load_checkpoint(out_dir)
    workers = _workers(o.workers)
    log.info("optimising %s (%s) with %s: %d parameters, popsize %d, %d worker(s); results in %s",
             cfg.task.name, cfg.reward.name, o.name, encoding.dimension, o.popsize, workers, out_dir)
    evaluator = make_evaluator(spec, workers)
    try:
        run = CmaRun(encoding, evaluator, settings, out_dir, robot, deterministic=not _noisy(spec.server, spec.task),
                     config_yaml=OmegaConf.to_yaml(cfg), summary_evaluator=lambda: make_evaluator(eval_spec, workers),
                     task_settings=spec.task, skill=SKILL[cfg.task.name])
        with _interrupts():
            summary = run.run(checkpoint)
    except KeyboardInterrupt:  # the run has written its checkpoint and said how to resume
        raise SystemExit(130) from None
    finally:
        evaluator.close()
    log.info("result (%s): %s; first success at generation %s, best at %s of %d", summary.figures.get("result"),
             _figures_line(summary.figures), summary.first_success_generation, summary.best_generation,
             summary.total_generations)
    log.info("results in %s (result.xml, best.xml, favourite.xml (each also _fcp), generations.csv, summary.json, "
             "checkpoint.pkl)", out_dir)
    return summary.best_fitness


def evaluate_skill(cfg: DictConfig, parts, out_dir: Path) -> float:
    if not cfg.behaviour.file:
        raise NaoLabError("mode=evaluate needs behaviour.file=<xml> (either format)")
    spec = world_spec(cfg, parts, evaluation=True)  # the config's mistakes first, then the file's
    behaviour = xml_io.load(cfg.behaviour.file, parts.robot)
    evaluator = make_evaluator(spec, _workers(cfg.evaluate.workers))
    try:
        if getattr(spec.task, "targeted", False):  # a fixed grid of targets, each as often
            grid = target_grid(spec.task.target_box, *cfg.evaluate.target_grid)
            reps = max(1, -(-cfg.evaluate.trials // len(grid)))
            jobs = [EvalJob(behaviour, trial_seed(cfg.evaluate.seed, 0, 0, k), target=t)
                    for k, t in enumerate(grid * reps)]
            outs = evaluator.evaluate(jobs)
        else:
            outs = evaluate_behaviour(evaluator, behaviour, cfg.evaluate.trials, cfg.evaluate.seed)
    finally:
        evaluator.close()
    figures = summarise_trials(spec.task, outs).figures
    result = {"behaviour": str(cfg.behaviour.file), "robot_type": parts.robot.type_id, **figures,
              "fitness_mean": float(np.nanmean([o.fitness for o in outs])) if outs else None,
              "task": asdict(spec.task), "referee": asdict(spec.referee)}
    (out_dir / "evaluation.json").write_text(json.dumps(result, indent=2))
    log.info("%s: %s", cfg.behaviour.file, _figures_line(figures))
    log.info("results in %s", out_dir / "evaluation.json")
    return figures.get("success_rate", figures.get("distance_mean"))


def _figures_line(f: dict) -> str:
    """One log line of a task's figures."""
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
