"""Evaluators: run a task's episodes for an optimiser, serially or in worker processes.

The optimiser never sees a simulator: it hands over ``EvalJob``s (a behaviour and the seed of
one trial) and gets the task's outcome records back, in order. A job's outcome depends only on
the job (each world restores its start snapshot, the seed drives all noise), so results do
not depend on the worker count or on which worker ran what. ``ProcessEvaluator`` keeps one
world per worker process; a worker that dies is replaced and its jobs re-run (a job that
kills workers ``max_retries`` times comes back as a failed, NaN-fitness outcome).
"""

from __future__ import annotations

import logging
import multiprocessing as mp
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Protocol

from nao_lab.behaviours.slots import SlotBehaviour
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.robot.model import build_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab import tasks
from nao_lab.tasks.getup import GetUpSettings
from nao_lab.tasks.kick import KickSettings

log = logging.getLogger("nao_lab")


@dataclass(frozen=True)
class WorldSpec:
    """Everything a worker needs to build its world and task: plain, picklable settings."""

    robot_type: int
    sim: Any  # an engine's settings (nao_lab.sim.engines)
    referee: RefereeSettings
    server: ServerSettings
    task: GetUpSettings | KickSettings
    reward: Any = None  # the task's reward settings (None: the task's own default)


@dataclass(frozen=True)
class EvalJob:
    behaviour: SlotBehaviour
    seed: int
    target: tuple[float, float] | None = None  # targeted kick: this trial's target (None: the task's own)


def _run_job(task, job: EvalJob):
    if job.target is not None:
        return task.run(job.behaviour, job.seed, target=job.target)
    return task.run(job.behaviour, job.seed)


class Evaluator(Protocol):
    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        """The outcomes of ``jobs``, in order; ``progress`` names the unit of a progress bar (None: none)."""

    def close(self) -> None: ...


def build_task(spec: WorldSpec):
    env = NaoEnv(robot=build_robot(spec.robot_type), sim=spec.sim, referee=spec.referee, server=spec.server,
                 start_pose=spec.task.start_pose, action_mode="targets_all", ball=tasks.needs_ball(spec.task))
    return tasks.make_task(env, spec.task, spec.reward)


class SerialEvaluator:
    """One world in this process."""

    def __init__(self, spec: WorldSpec) -> None:
        self.task = build_task(spec)

    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        bar = _bar(len(jobs), progress)
        out = []
        for j in jobs:
            out.append(_run_job(self.task, j))
            bar.update(1)
        bar.close()
        return out

    def close(self) -> None:
        self.task.env.close()


_TASK = None  # this worker's task (one world)


def _init_worker(spec: WorldSpec) -> None:
    global _TASK
    logging.getLogger().setLevel(logging.WARNING)
    _watch_parent()
    _TASK = build_task(spec)


def _watch_parent() -> None:
    """Exit when the optimiser's process dies (killed, not shut down): no orphaned worlds."""
    import os
    import threading
    import time

    parent = os.getppid()

    def watch() -> None:
        while True:
            time.sleep(1.0)
            if os.getppid() != parent:
                os._exit(0)

    threading.Thread(target=watch, daemon=True).start()


def _run(job: EvalJob):
    assert _TASK is not None
    return _run_job(_TASK, job)


class ProcessEvaluator:
    """``workers`` processes, one world each."""

    def __init__(self, spec: WorldSpec, workers: int, max_retries: int = 3) -> None:
        if workers < 1:
            raise ValueError(f"optimiser.workers={workers} must be >= 1")
        self.spec, self.workers, self.max_retries = spec, workers, max_retries
        self.replaced = 0
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"),
                                   initializer=_init_worker, initargs=(self.spec,))

    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        results: list = [None] * len(jobs)
        tries = [0] * len(jobs)
        pending = set(range(len(jobs)))
        bar = _bar(len(jobs), progress)
        while pending:
            futures = {self._pool.submit(_run, jobs[i]): i for i in sorted(pending)}
            waiting = set(futures)
            while waiting:  # until all are done or one failed
                done, waiting = wait(waiting, return_when=FIRST_COMPLETED)
                bar.update(sum(1 for f in done if f.exception() is None))
                if any(f.exception() is not None for f in done):
                    break
            broken = False
            for fut in list(futures):
                i = futures[fut]
                if not fut.done():
                    fut.cancel()
                    continue
                err = fut.exception()
                if err is None:
                    results[i] = fut.result()
                    pending.discard(i)
                elif isinstance(err, BrokenProcessPool):
                    broken = True
                    tries[i] += 1
                    if tries[i] >= self.max_retries:
                        log.error("a candidate crashed a worker %d times; scored as failed", tries[i])
                        results[i] = tasks.failed_outcome(self.spec.task)
                        pending.discard(i)
                else:
                    raise err
            if broken:
                self.replaced += 1
                log.warning("a worker died: replacing the workers and re-running %d evaluations", len(pending))
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
        bar.close()
        return [r for r in results if r is not None]

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class _NoBar:
    def update(self, n: int) -> None:
        pass

    def close(self) -> None:
        pass


def _bar(total: int, unit: str | None):
    """A progress bar over ``total`` jobs (tqdm, on stderr) named ``unit``, or nothing."""
    if unit is None:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc=unit, unit="trial", dynamic_ncols=True, leave=True)


def make_evaluator(spec: WorldSpec, workers: int) -> Evaluator:
    return SerialEvaluator(spec) if workers == 1 else ProcessEvaluator(spec, workers)
