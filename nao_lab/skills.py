"""The optimisation and evaluation modes: config -> encoding, evaluator, optimiser -> records."""

from __future__ import annotations

import json
import logging
import os
from dataclasses import asdict, replace
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from nao_lab.behaviours import xml_io
from nao_lab.errors import NaoLabError
from nao_lab.optimisers.cma_es import CmaRun, CmaSettings, evaluate_behaviour, summarise_trials
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import WorldSpec, make_evaluator
from nao_lab.tasks.getup import GetUpSettings

log = logging.getLogger("nao_lab")
TASKS = ("getup",)
OPTIMISERS = ("cma",)


def task_settings(cfg: DictConfig) -> GetUpSettings:
    if cfg.task.name not in TASKS:
        raise NaoLabError(f"task={cfg.task.name!r} is not available yet: choose one of {', '.join(TASKS)}")
    fields = {k: v for k, v in OmegaConf.to_container(cfg.task).items() if k != "name"}
    return GetUpSettings(**fields, reward=cfg.reward.name, gamma=cfg.reward.gamma, profile=cfg.behaviour.profile)


def world_spec(cfg: DictConfig, parts, evaluation: bool = False) -> WorldSpec:
    server = parts.server
    if evaluation:  # the evaluation noise replaces the search's
        e = cfg.evaluate
        server = replace(server, beam_noise_xy=e.beam_noise_xy, beam_noise_angle=e.beam_noise_angle,
                         noise_joint=e.noise_joint, noise_command=e.noise_command)
    return WorldSpec(parts.robot.type_id, parts.sim, parts.referee, server, task_settings(cfg))


def _workers(n: int) -> int:
    return n if n > 0 else (os.cpu_count() or 1)


def _noisy(server) -> bool:
    return any(getattr(server, k) > 0 for k in ("beam_noise_xy", "beam_noise_angle", "noise_joint", "noise_gyro",
                                                 "noise_acc", "noise_command"))


def optimise_skill(cfg: DictConfig, parts, out_dir: Path) -> float:
    o = cfg.optimiser
    if o.name not in OPTIMISERS:
        raise NaoLabError(f"optimiser={o.name!r} is not available yet: choose one of {', '.join(OPTIMISERS)}")
    robot = parts.robot
    b = cfg.behaviour
    init = xml_io.load(b.init_file, robot) if b.init_file else None
    encoding = SlotEncoding(robot, b.slots, b.symmetric, init, b.search_radius, b.delta_min, b.delta_max)
    settings = CmaSettings(popsize=o.popsize, sigma0=o.sigma0, seed=o.seed, max_generations=o.max_generations,
                           max_wall_time=o.max_wall_time, target_fitness=o.target_fitness, trials=o.trials,
                           checkpoint_every=o.checkpoint_every, summary_trials=o.summary_trials,
                           options=OmegaConf.to_container(o.options))
    checkpoint = None
    if cfg.resume:
        out_dir = Path(cfg.resume)
        checkpoint = CmaRun.load_checkpoint(out_dir)
    workers = _workers(o.workers)
    spec, eval_spec = world_spec(cfg, parts), world_spec(cfg, parts, evaluation=True)
    log.info("optimising %s (%s) with %s: %d parameters, popsize %d, %d worker(s); results in %s",
             cfg.task.name, cfg.reward.name, o.name, encoding.dimension, o.popsize, workers, out_dir)
    evaluator = make_evaluator(spec, workers)
    try:
        run = CmaRun(encoding, evaluator, settings, out_dir, robot, deterministic=not _noisy(spec.server),
                     config_yaml=OmegaConf.to_yaml(cfg), summary_evaluator=lambda: make_evaluator(eval_spec, workers))
        summary = run.run(checkpoint)
    except KeyboardInterrupt:  # the run has written its checkpoint and said how to resume
        raise SystemExit(130) from None
    finally:
        evaluator.close()
    log.info("success %.1f%% (95%% CI %.1f-%.1f%%) over %d fresh trials, mean time to stand %s, "
             "first success at generation %s, best at %s of %d, fouls %.2f per trial",
             100 * summary.success_rate, 100 * summary.success_ci95[0], 100 * summary.success_ci95[1],
             o.summary_trials, f"{summary.duration_mean:.3f} s" if summary.duration_mean else "-",
             summary.first_success_generation, summary.best_generation, summary.total_generations, summary.fouls_mean)
    log.info("results in %s (generations.csv, best.xml, best_fcp.xml, summary.json, checkpoint.pkl)", out_dir)
    return summary.best_fitness


def evaluate_skill(cfg: DictConfig, parts, out_dir: Path) -> float:
    if not cfg.behaviour.file:
        raise NaoLabError("mode=evaluate needs behaviour.file=<xml> (either format)")
    behaviour = xml_io.load(cfg.behaviour.file, parts.robot)
    spec = world_spec(cfg, parts, evaluation=True)
    evaluator = make_evaluator(spec, _workers(cfg.evaluate.workers))
    try:
        outs = evaluate_behaviour(evaluator, behaviour, cfg.evaluate.trials, cfg.evaluate.seed)
    finally:
        evaluator.close()
    s = summarise_trials(outs)
    result = {"behaviour": str(cfg.behaviour.file), "robot_type": parts.robot.type_id, "trials": len(outs),
              "success_rate": s.success_rate, "success_ci95": list(s.success_ci95), "duration_mean": s.duration_mean,
              "fouls_mean": s.fouls_mean, "fitness_mean": float(sum(o.fitness for o in outs) / max(len(outs), 1)),
              "task": asdict(spec.task), "referee": asdict(spec.referee)}
    (out_dir / "evaluation.json").write_text(json.dumps(result, indent=2))
    log.info("%s: success %.1f%% (95%% CI %.1f-%.1f%%) over %d trials, mean time to stand %s, fouls %.2f per trial",
             cfg.behaviour.file, 100 * s.success_rate, 100 * s.success_ci95[0], 100 * s.success_ci95[1], len(outs),
             f"{s.duration_mean:.3f} s" if s.duration_mean else "-", s.fouls_mean)
    log.info("results in %s", out_dir / "evaluation.json")
    return s.success_rate
