"""``optimiser=ppo`` from the command line: config -> the policy's world -> ``PpoRun`` -> records;
and the policy file played by mode=evaluate (``behaviour=neural``), in the world it was made in."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from nao_lab import tasks
from nao_lab.behaviours.neural import ActionMode
from nao_lab.config import settings
from nao_lab.errors import NaoLabError
from nao_lab.optimisers.cma_es import summarise_trials
from nao_lab.optimisers.imitation import load_teachers, references
from nao_lab.optimisers.ppo import PpoRun, PpoSettings
from nao_lab.records import write_json
from nao_lab.stats import finite_mean
from nao_lab.replay import check_own_run, command_line, restore_run_config
from nao_lab.worlds import build_parts, make_evaluator, play_trials, world_spec, worker_count

log = logging.getLogger("nao_lab")
def train_policy(cfg: DictConfig, out_dir: Path) -> float:
    checkpoint = None
    if cfg.resume:  # the run's own config, the budget from this command line
        out_dir = Path(cfg.resume)
        checkpoint = PpoRun.load_checkpoint(out_dir)
        check_own_run(out_dir, checkpoint.get("config", ""), "checkpoint.pt")
        cfg = restore_run_config(cfg, checkpoint.get("config", ""), cfg.resume, command_line())
    o = settings(cfg.optimiser)
    if not isinstance(o, PpoSettings):
        raise NaoLabError(f"resume={cfg.resume}: a PPO run's checkpoint, but optimiser={o.name}")
    parts = build_parts(cfg)
    spec, eval_spec = policy_worlds(cfg, parts, o)
    if o.teachers and checkpoint is None:  # their mistakes before any network is built
        teachers = load_teachers(o.teachers, spec.task, parts.robot)
        if o.action_mode == ActionMode.residual:
            references(teachers, spec.task)
            if spec.task.extra_starts:
                raise NaoLabError("optimiser.action_mode=residual: task.extra_starts have no reference get-up "
                                  "(a residual policy corrects a get-up from a fall)")
    workers = worker_count(o.workers, "optimiser.workers")
    skill = tasks.kind(cfg.task.name).title
    log.info("training a %s policy (%s) with PPO on %s: %d frames per batch, %d worker(s), budget %d frames; results in %s",
             skill, cfg.reward.name, cfg.sim.engine, o.frames_per_batch, workers, o.total_frames, out_dir)
    run = PpoRun(o, spec, eval_spec, out_dir, OmegaConf.to_yaml(cfg), workers, skill)
    if checkpoint is not None and checkpoint["frames"] >= o.total_frames:
        log.info("resume=%s: the run has its %d frames (optimiser.total_frames=%d); nothing to train", out_dir,
                 checkpoint["frames"], o.total_frames)
        run.restore(checkpoint)
        stop = "optimiser.total_frames reached"
    else:
        try:
            stop = run.run(checkpoint).figures["stop"]
        except KeyboardInterrupt:
            raise SystemExit(130) from None
    record = {}
    e = settings(cfg.evaluate)
    if o.summary_trials > 0:  # the final policy in fresh noisy trials, as a slot behaviour's result
        evaluator = make_evaluator(eval_spec, workers)
        try:
            outs = play_trials(evaluator, run.behaviour(), spec.task, o.summary_trials, e.seed, e.target_grid)
        finally:
            evaluator.close()
        record = summarise_trials(spec.task, outs).figures
        record["result_fitness_mean"] = finite_mean([x.fitness for x in outs])
        log.info("result (policy.pt): %s", tasks.describe(spec.task, record))
    record.update(result="policy.pt", total_iterations=run.iteration, frames=run.frames, wall_time=run.wall,
                  imitation_frames=run.imitation_frames,
                  stop=stop, best_evaluation=run.best_eval if np.isfinite(run.best_eval) else None)
    write_json(out_dir / "summary.json", record)
    log.info("results in %s: policy.pt (evaluate: nao-lab mode=evaluate behaviour=neural behaviour.checkpoint=%s), "
             "best_policy.pt, progress.csv, evaluation.csv, learning.png, summary.json, checkpoint.pt",
             out_dir, out_dir / "policy.pt")
    return float(record.get("result_fitness_mean", np.nan))


def policy_worlds(cfg: DictConfig, parts, o: PpoSettings):
    """(the training world, the evaluation's): the training world has the search's noise, or the
    evaluation's with ``optimiser.noisy_training`` (domain randomisation)."""
    spec = world_spec(cfg, parts, evaluation=o.noisy_training, neural=True, observe_action=o.observe_action)
    return spec, world_spec(cfg, parts, evaluation=True, neural=True, observe_action=o.observe_action)


