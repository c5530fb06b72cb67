"""What a ``nao-lab`` run does: config in, plain objects built once, the mode run, a summary out."""

from __future__ import annotations

import _thread
import logging
import multiprocessing
import os
import threading
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from nao_lab.config import Mode, settings, typed
from nao_lab.records import write_json
from nao_lab.recorders.league_rerun import send_league_episode
from nao_lab.recorders.rerun import RerunSettings, close_stream, open_stream
from nao_lab.robot.facts import CYCLE
from nao_lab.robot.league_robots import LeagueRobotSettings
from nao_lab.sim import league_play
from nao_lab.sim.league_link import LeanLink
from nao_lab.skills import evaluate_skill, optimise_skill, replay_skill
from nao_lab.summarise import summarise_grid
from nao_lab.worlds import Parts, build_parts, make_env

log = logging.getLogger("nao_lab")
_LAUNCHER_GONE = threading.Event()  # set in a grid job whose launcher died


def run_experiment(cfg: DictConfig) -> float | None:
    """Run ``cfg``'s mode. ``cfg`` is any full config: composed by Hydra, or a run's stored one."""
    _stop_with_the_launcher()
    try:
        return _run_mode(cfg)
    finally:
        if _LAUNCHER_GONE.is_set():  # the job has checkpointed: nothing is left to hand its result to
            logging.shutdown()
            os._exit(130)


def _run_mode(cfg: DictConfig) -> float | None:
    cfg = typed(cfg)
    out_dir = Path.cwd() if not _hydra_dir() else Path(_hydra_dir())
    return MODES[cfg.mode](cfg, out_dir)


def _check_mode(cfg: DictConfig, out_dir: Path) -> float:
    settings(cfg.check), settings(cfg.env)  # their ranges, before any world is built
    robot = settings(cfg.robot)
    if isinstance(robot, LeagueRobotSettings):  # the 2026 league's robots play in their own world
        return _check_league(cfg, robot.build(), out_dir)
    return _check(cfg, build_parts(cfg))


def _summarise_mode(cfg: DictConfig, out_dir: Path) -> None:
    summarise_grid(settings(cfg.summarise))


def _demo_mode(cfg: DictConfig, out_dir: Path) -> float:
    settings(cfg.demo), settings(cfg.env)
    return _demo(cfg, build_parts(cfg), out_dir)


def _train(cfg: DictConfig, out_dir: Path) -> float:
    from nao_lab.training import train_policy  # torch's 2 s of import only for a PPO run

    return train_policy(cfg, out_dir)


# optimiser.name -> what runs its search (mode=run)
OPTIMISERS = {"cma": optimise_skill, "ppo": _train}


def _run_search(cfg: DictConfig, out_dir: Path) -> float:
    ppo_run = cfg.resume and (Path(cfg.resume) / "checkpoint.pt").exists()  # a PPO run's checkpoint: PPO resumes it
    return OPTIMISERS["ppo" if ppo_run else str(cfg.optimiser.name)](cfg, out_dir)


# mode -> what it does: each takes the typed config and the run directory
MODES = {Mode.run: _run_search, Mode.evaluate: evaluate_skill, Mode.replay: replay_skill, Mode.check: _check_mode,
         Mode.summarise: _summarise_mode, Mode.demo: _demo_mode}


def _stop_with_the_launcher() -> None:
    """A grid job in a joblib worker process stops as if interrupted (checkpoint, then exit) when
    the nao-lab process that launched it dies: killed, its job processes would run on unseen."""
    if multiprocessing.parent_process() is None or getattr(_stop_with_the_launcher, "watching", False):
        return  # not a launched job (a plain run, a test), or already watched
    parent = os.getppid()
    _stop_with_the_launcher.watching = True

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        log.warning("the grid's launcher (pid %d) is gone: this job stops (its checkpoint is kept)", parent)
        _LAUNCHER_GONE.set()
        _thread.interrupt_main()  # KeyboardInterrupt in the job: the run checkpoints, run_experiment exits
        time.sleep(300)  # a job stuck past its checkpoint still goes
        os._exit(130)

    threading.Thread(target=watch, daemon=True).start()


def _hydra_dir() -> str | None:
    try:
        return HydraConfig.get().runtime.output_dir
    except Exception:  # outside a Hydra run (tests call run_experiment directly)
        return None


def _check(cfg: DictConfig, parts: Parts) -> float:
    """Robot summary, then a passive episode (every motor commanded to speed 0)."""
    for line in parts.robot.summary().splitlines():
        log.info(line)
    env = make_env(parts, cfg.env.start_pose, action_mode="speeds", ball=cfg.env.ball)
    try:
        _, info = env.reset(seed=cfg.seed)
        zeros = np.zeros(env.action_space.shape)
        t0 = time.perf_counter()
        for _ in range(cfg.check.cycles):
            _, _, terminated, _, info = env.step(zeros)
            if terminated:
                break
        rate = cfg.check.cycles / (time.perf_counter() - t0)
    finally:
        env.close()
    log.info("passive episode from %s: %d cycles, head height %.3f m, fouls %d, sim_failed %s, %.0f cycles/s",
             cfg.env.start_pose, cfg.check.cycles, info["head_height"], info["fouls"], info["sim_failed"], rate)
    return info["head_height"]


def _check_league(cfg: DictConfig, spec, out_dir: Path) -> float:
    """A league 2026 robot's summary and the facts of playing it, then a passive episode: the
    ready stance held ``check.cycles`` cycles on the lean world (the server's physics), recorded
    for Rerun with the robot's meshes if ``recorder=rerun``."""
    for line in spec.summary().splitlines():
        log.info(line)
    facts = league_play.measure(spec)
    for line in facts.lines():
        log.info(line)
    recorder = settings(cfg.recorder)
    recording = isinstance(recorder, RerunSettings)
    seen: list = []
    with LeanLink(spec.name, poses=recording) as link:
        ready = league_play.stance(spec, link.layout, "ready")
        t0 = time.perf_counter()
        heights = league_play.hold(link, league_play.placement(spec), ready, cfg.check.cycles * CYCLE, seen)
        rate = cfg.check.cycles / (time.perf_counter() - t0)
        layout = link.layout
    log.info("passive episode, ready stance: %d cycles, torso height %.3f m (lowest %.3f), %.0f cycles/s (lean world)",
             cfg.check.cycles, heights[-1], heights.min(), rate)
    if recording:  # recorder=rerun: the episode drawn with the robot's meshes
        rec = open_stream(recorder, out_dir, f"check {spec.name}")
        try:
            send_league_episode(rec, spec, layout, np.array(seen), "check")
        finally:
            close_stream(rec, recorder.flush_timeout)
    return float(heights[-1])


@dataclass(frozen=True)
class DemoSummary:
    """What the demo episode leaves in ``demo.json``."""

    robot_type: int
    start_pose: str
    cycles: int
    sim_time: float
    head_height_final: float
    head_height_min: float
    fouls: int
    sim_failed: bool
    cycles_per_second: float


def _demo(cfg: DictConfig, parts: Parts, out_dir: Path) -> float:
    """Stand and wave the arms on sine targets: the simulator end to end, with a summary file."""
    env = make_env(parts, cfg.env.start_pose, action_mode="targets", ball=cfg.env.ball)
    try:
        _, info = env.reset(seed=cfg.seed)
        names = env.action_joints
        start = np.array(env.sim.last.q)[[env.robot.joint_names.index(n) for n in names]]
        arms = np.array([n[1:3] == "aj" and n[-1] in "12" for n in names])
        cycles = round(cfg.demo.seconds / env.sim.cycle)
        heights = []
        t0 = time.perf_counter()
        for k in range(cycles):
            wave = cfg.demo.amplitude_deg * np.sin(2 * np.pi * cfg.demo.frequency_hz * k * env.sim.cycle)
            target = start + np.where(arms, wave, 0.0)
            _, _, terminated, _, info = env.step(np.clip(target, env.action_space.low, env.action_space.high))
            heights.append(info["head_height"])
            if terminated:
                break
        rate = len(heights) / (time.perf_counter() - t0)
    finally:
        env.close()
    summary = DemoSummary(parts.robot.type_id, cfg.env.start_pose, len(heights), info["sim_time"],
                          info["head_height"], float(min(heights)), info["fouls"], info["sim_failed"], rate)
    path = out_dir / "demo.json"
    write_json(path, asdict(summary))
    log.info("demo: %d cycles (%.1f s) from %s, head height %.3f m (min %.3f), fouls %d, %.0f cycles/s",
             summary.cycles, summary.sim_time, summary.start_pose, summary.head_height_final,
             summary.head_height_min, summary.fouls, rate)
    log.info("results in %s", path)
    return summary.head_height_final
