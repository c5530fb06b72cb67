"""The worlds a run plays in, from its config: the engine, robot, server and referee translated
once (``Parts``), what each worker builds its world and task from (``WorldSpec``), the trials of
a behaviour in them, and how many workers a job may use."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from nao_lab import tasks
from nao_lab.config import settings
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.errors import NaoLabError
from nao_lab.optimisers.cma_es import evaluate_behaviour, trial_seed
from nao_lab.optimisers.evaluator import EvalJob, Evaluator, ProcessEvaluator, SerialEvaluator, WorldSpec, machine_cores
from nao_lab.optimisers.ray_evaluator import RayEvaluator
from nao_lab.robot import LeagueRobotSpec, RobotModel
from nao_lab.sim.engines import check_noise, check_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import PHYSICS_KEYS, ServerSettings

# the noise keys evaluate (conf/noise/evaluation.yaml) sets, which replace the search's in an evaluation
EVALUATION_NOISE = ("beam_noise_xy", "beam_noise_angle", "noise_joint", "noise_command", *PHYSICS_KEYS)
from nao_lab.tasks.kick import target_grid


@dataclass(frozen=True)
class Parts:
    """The world's settings, translated from the config once."""

    robot: RobotModel | LeagueRobotSpec
    sim: Any  # the engine's settings (nao_lab.sim.engines)
    server: ServerSettings
    referee: RefereeSettings


def build_parts(cfg: DictConfig) -> Parts:
    robot, sim = settings(cfg.robot).build(), settings(cfg.sim)
    check_robot(robot, sim)  # a T1 on a NAO engine, a NAO on the league's: one line
    return Parts(robot=robot, sim=sim, server=settings(cfg.server), referee=settings(cfg.referee))


def make_env(parts: Parts, start_pose: str, action_mode: str = "targets", ball: bool = False, task=None) -> NaoEnv:
    return NaoEnv(robot=parts.robot, sim=parts.sim, referee=parts.referee, server=parts.server,
                  start_pose=start_pose, action_mode=action_mode, ball=ball, task=task)



def world_spec(cfg: DictConfig, parts: Parts, evaluation: bool = False, neural: bool = False,
               observe_action: bool = False) -> WorldSpec:
    """What every worker builds its world and task from (``neural``: a policy's environment); the
    config's mistakes are found here, in one line, before any world is built."""
    server = parts.server
    if evaluation:  # the evaluation noise replaces the search's
        e = settings(cfg.evaluate)
        server = replace(server, **{k: getattr(e, k) for k in EVALUATION_NOISE})
    check_noise(parts.sim, server)
    task, reward = settings(cfg.task), settings(cfg.reward)
    try:
        tasks.check(task, reward, parts.robot, neural)
    except ValueError as err:
        raise NaoLabError(str(err)) from None
    return WorldSpec(parts.robot.type_id, parts.sim, parts.referee, server, task, reward, neural, observe_action)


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


def _joblib_share(launcher, cores: int) -> tuple[int | None, str]:
    n = int(launcher.get("n_jobs", -1))
    jobs = n if n > 0 else max(1, cores + 1 + n)  # joblib: -1 is every core, -2 all but one
    if jobs > cores:
        raise NaoLabError(f"hydra.launcher.n_jobs={jobs} runs more jobs at once than the {cores} cores here: "
                          f"set hydra.launcher.n_jobs<={cores}")
    return max(1, cores // jobs), f"{jobs} parallel jobs (hydra.launcher.n_jobs)"


def _ray_share(launcher, cores: int) -> tuple[int | None, str]:
    remote = launcher.get("ray", {}).get("remote", {}) or {}
    return max(1, int(remote.get("num_cpus", 1))), "the Ray launcher's jobs (hydra.launcher.ray.remote.num_cpus)"


def _submitit_share(launcher, cores: int) -> tuple[int | None, str]:
    if not launcher.get("cpus_per_task"):
        return None, ""
    return int(launcher.cpus_per_task), "the submitit launcher's jobs (hydra.launcher.cpus_per_task)"


# a grid launcher (its _target_) -> the cores each of its jobs may use; any other runs one job at a time
LAUNCHER_SHARES = {
    "hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher": _joblib_share,
    "hydra_plugins.hydra_ray_launcher.ray_launcher.RayLauncher": _ray_share,
    "hydra_plugins.hydra_ray_launcher.ray_aws_launcher.RayAWSLauncher": _ray_share,
    "hydra_plugins.hydra_submitit_launcher.submitit_launcher.SlurmLauncher": _submitit_share,
    "hydra_plugins.hydra_submitit_launcher.submitit_launcher.LocalLauncher": _submitit_share,
}


def job_cores() -> tuple[int | None, str]:
    """(cores this grid job may use, why), or (None, "") outside a grid. Joblib's local jobs share
    the machine (``hydra.launcher.n_jobs`` at once); a Ray launcher's job has the CPUs it asked
    for (``hydra.launcher.ray.remote.num_cpus``, Ray's default 1); a submitit job (Slurm, local)
    its ``cpus_per_task``."""
    try:
        hc = HydraConfig.get()
    except ValueError:  # not under Hydra (tests, the bench)
        return None, ""
    if hc.mode != RunMode.MULTIRUN:
        return None, ""
    share = LAUNCHER_SHARES.get(str(hc.launcher.get("_target_", "")))
    return share(hc.launcher, machine_cores()) if share else (None, "")  # the basic launcher: one job at a time


def play_trials(evaluator, behaviour, task, trials: int, seed: int, grid: tuple[int, int]) -> list:
    """``trials`` noisy trials of ``behaviour`` (slots or a policy), seeds from ``seed``; a targeted
    kick plays a fixed grid of targets (``evaluate.target_grid``), each as often."""
    if task.targeted:
        cells = target_grid(task.target_box, *grid)
        reps = max(1, -(-trials // len(cells)))
        jobs = [EvalJob(behaviour, trial_seed(seed, 0, 0, k), target=t) for k, t in enumerate(cells * reps)]
        return evaluator.evaluate(jobs, progress="trials")
    return evaluate_behaviour(evaluator, behaviour, trials, seed)


def _local(spec: WorldSpec, workers: int, address: str | None) -> Evaluator:
    return SerialEvaluator(spec) if workers == 1 else ProcessEvaluator(spec, workers)


# optimiser.evaluator -> (its evaluator, how many workers a setting of n gives it): a local pool's
# are this job's share of the cores (worker_count); Ray's the cluster's CPUs (0: all of them)
EVALUATORS = {
    "process": (_local, worker_count),
    "ray": (lambda spec, workers, address: RayEvaluator(spec, workers, address), lambda n, key: n),
}


def evaluator_workers(n: int, key: str, kind: str = "process") -> int:
    """The workers ``key`` = ``n`` gives an evaluator of ``kind``."""
    return EVALUATORS[kind][1](n, key)


def make_evaluator(spec: WorldSpec, workers: int, kind: str = "process", address: str | None = None) -> Evaluator:
    """An evaluator of ``kind`` (``optimiser.evaluator``: ``process``, this machine's worker
    processes, one worker: this process; ``ray``, Ray actors on a local Ray or the cluster at
    ``address``) with ``workers`` (``evaluator_workers``)."""
    return EVALUATORS[kind][0](spec, workers, address)
