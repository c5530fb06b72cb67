"""Evaluators: run a task's episodes for an optimiser, serially or in worker processes.

The optimiser never sees a simulator: it hands over ``EvalJob``s (a behaviour and the seed of
one trial) and gets the task's outcome records back, in order. A job's outcome depends only on
the job (each world restores its start snapshot, the seed drives all noise), so results do
not depend on the worker count or on which worker ran what.

Failures belong to the job that failed. ``ProcessEvaluator`` keeps one single-process pool per
worker, one world each, and gives each pool one job at a time, so a worker that dies (killed,
out of memory, a crash in the engine) names its job: that job is re-run in a fresh worker, and
after ``max_retries`` deaths it comes back as the task's failed outcome (NaN fitness, which
CMA-ES scores below the generation's worst); the other jobs are not disturbed. A job that
raises comes back as a failed outcome at once, its traceback in the log. Workers are capped at
the machine's cores, never see Ctrl-C (the run handles it, once) and exit within a second or two
of the run's death, whatever they were doing (each watches the run's pid; Linux's parent-death
signal ties them to the fork server they are forked from).

Why not pebble's ProcessPool (which replaces a dead worker and names its task too): measured
with pebble 5.1.3, a worker whose initializer raises (a world that cannot be built) is respawned
with its traceback logged each time, and the scheduled futures are never resolved (0 of 2 done
after 10 s; without a timeout the run waits forever), where this pool says so in one line. Why not
Ray's ActorPool for the Ray evaluator: its ``get_next_unordered`` raises ``ActorDiedError`` without
the value the actor was running, so the retry could not name its trial. Both evaluators share
``schedule`` below instead.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import signal
import threading
import time
import traceback
from collections import deque
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Protocol

from tqdm import tqdm

from nao_lab.behaviours.slots import SlotBehaviour
from nao_lab.errors import NaoLabError, WorldDied
from nao_lab.parent_death import kill_me_with_my_parent
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab import tasks

log = logging.getLogger("nao_lab")


@dataclass(frozen=True)
class WorldSpec:
    """Everything a worker needs to build its world and task: plain, picklable settings."""

    robot_type: int
    sim: Any  # an engine's settings (nao_lab.sim.engines)
    referee: RefereeSettings
    server: ServerSettings
    task: Any  # the task's settings (nao_lab.tasks)
    reward: Any = None  # the task's reward settings (None: the task's own default)
    neural: bool = False  # a policy's episodes (its environment task), not a slot behaviour's
    observe_action: bool = False  # neural: the policy observes its previous action


@dataclass(frozen=True)
class EvalJob:
    behaviour: SlotBehaviour  # or a NeuralBehaviour (spec.neural)
    seed: int
    target: tuple[float, float] | None = None  # targeted kick: this trial's target (None: the task's own)


def run_job(task, job: EvalJob):
    if job.target is not None:
        return task.run(job.behaviour, job.seed, target=job.target)
    return task.run(job.behaviour, job.seed)


class Evaluator(Protocol):
    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        """The outcomes of ``jobs``, in order; ``progress`` names the unit of a progress bar (None: none)."""

    def close(self, keep_cluster: bool = False) -> None:
        """Its workers end; ``keep_cluster``: a local Ray it started stays up for the evaluator that
        follows it in the same run (the summary's), which would otherwise start one again (9 s here)."""


def build_task(spec: WorldSpec):
    if spec.neural:
        return tasks.PolicyRunner(tasks.policy_env(spec, spec.observe_action))
    return tasks.slot_task(spec)


def raised_outcome(spec: WorldSpec, err: BaseException, what: str):
    """A job that raised: its failed outcome, the traceback in the log (the worker's, if remote)."""
    log.error("%s raised %s: scored as a failed trial\n%s", what, type(err).__name__,
              "".join(traceback.format_exception(err)).rstrip())
    return tasks.failed_outcome(spec.task)


class SerialEvaluator:
    """One world in this process."""

    def __init__(self, spec: WorldSpec) -> None:
        self.spec = spec
        self.task = build_task(spec)

    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        out = []
        with progress_bar(len(jobs), progress) as bar:
            for j in jobs:
                out.append(self._run(j))
                bar.update(1)
        return out

    def _run(self, job: EvalJob, retries: int = 3):
        for attempt in range(retries + 1):
            try:
                return run_job(self.task, job)
            except WorldDied as err:  # the world died (a server under it): a new one, and the trial again
                log.error("%s: a new world%s", err, f", the trial (seed {job.seed}) again" if attempt < retries else "")
                self.task.env.close()
                self.task = build_task(self.spec)
            except Exception as err:  # the job's own failure, not the run's
                return raised_outcome(self.spec, err, f"the trial with seed {job.seed}")
        return tasks.failed_outcome(self.spec.task)

    def close(self, keep_cluster: bool = False) -> None:
        if self.task is not None:  # closing twice is harmless
            self.task.env.close()
            self.task = None


_TASK = None  # this worker's task (one world)
# Workers are forked from a server process that has imported this module (its worlds' engines,
# numba's kernels) once for the run: a spawned worker paid 1.6 s of imports each, a summary's and
# a replaced one's again. The fork server starts with the run's first worker, signals masked as
# that worker's (see ``_submit``), and exits when the run's process does.
_CONTEXT = mp.get_context("forkserver")
_CONTEXT.set_forkserver_preload([__name__])


def _init_worker(spec: WorldSpec, run: int) -> None:
    global _TASK
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGTERM})  # SIGINT stays blocked: Ctrl-C is the run's
    _die_with(run)
    logging.getLogger().setLevel(logging.WARNING)
    _TASK = build_task(spec)


def _die_with(run: int) -> None:
    """Exit when the run's process dies (killed, not shut down): no orphaned worlds. Our parent is
    the run's fork server (``_CONTEXT``), which lives while any of its workers holds the pipe it
    watches: so each worker watches the run's pid itself, and the server ends after the last
    worker (the parent-death signal covers a server killed on its own)."""
    kill_me_with_my_parent()

    import psutil

    def gone() -> bool:  # a killed run stays a zombie until whoever started it reaps it: gone too
        try:
            return psutil.Process(run).status() == psutil.STATUS_ZOMBIE
        except psutil.NoSuchProcess:
            return True

    if gone():
        os._exit(0)

    def watch() -> None:
        while True:
            time.sleep(0.5)
            if gone():
                os._exit(0)

    threading.Thread(target=watch, daemon=True).start()


def _run(job: EvalJob):
    assert _TASK is not None
    return run_job_in_worker(_TASK, job)


def run_job_in_worker(task, job: EvalJob):
    """``run_job`` in a worker process (a pool's, an actor's): a world that died under it (the
    league's or the old league's server, ``WorldDied``) ends the worker, so the evaluator replaces it, world and all,
    and runs the job again, as for any worker's death."""
    try:
        return run_job(task, job)
    except WorldDied as err:
        log.error("%s: this worker is replaced and its trial (seed %d) runs again", err, job.seed)
        logging.shutdown()
        os._exit(3)


class ProcessEvaluator:
    """``workers`` processes (at most the machine's cores), one world each, one job each at a time."""

    def __init__(self, spec: WorldSpec, workers: int, max_retries: int = 3) -> None:
        if workers < 1:
            raise ValueError(f"optimiser.workers={workers} must be >= 1")
        cores = machine_cores()
        if workers > cores:
            log.warning("%d workers asked for, %d cores here: %d workers", workers, cores, cores)
            workers = cores
        self.spec, self.workers, self.max_retries = spec, workers, max_retries
        self.replaced = 0
        self._pools = [self._new_pool() for _ in range(workers)]
        self._started = [False] * workers  # has the pool started its worker

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(1, mp_context=_CONTEXT, initializer=_init_worker, initargs=(self.spec, os.getpid()))

    def _submit(self, k: int, job: EvalJob):
        """Submit to pool ``k``. Its first submit starts its worker, with SIGINT blocked: the mask
        survives the worker's exec, so a terminal's Ctrl-C (sent to every process of the group)
        reaches only the run, which shuts the workers down; here it waits until the worker exists."""
        if self._started[k]:
            return self._pools[k].submit(_run, job)
        # SIGTERM too, and the run's own handlers held back until the worker is spawned: an
        # interrupt raised in the middle of writing its start-up data would leave it a truncated
        # pickle (and a traceback). The mask is the worker's at its start (it unblocks SIGTERM
        # itself); the held handlers cover a signal that another thread of ours received.
        sigs, held = (signal.SIGINT, signal.SIGTERM), []
        main = threading.current_thread() is threading.main_thread()
        old = {sig: signal.signal(sig, lambda signum, frame: held.append(signum)) for sig in sigs} if main else {}
        signal.pthread_sigmask(signal.SIG_BLOCK, set(sigs))
        try:
            fut = self._pools[k].submit(_run, job)
            self._started[k] = True
            return fut
        finally:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, set(sigs))
            for sig, handler in old.items():
                signal.signal(sig, handler)
            if held:
                signal.raise_signal(held[0])  # now, to the handler the run has

    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        def wait_any(futures):
            return wait(futures, return_when=FIRST_COMPLETED)[0]

        def collect(fut):
            err = fut.exception()
            if isinstance(err, BrokenProcessPool):  # this worker died running this job
                raise WorkerDied
            return fut.result()  # the job's own exception, if it raised

        def replace(k: int) -> None:
            self._pools[k].shutdown(wait=False, cancel_futures=True)
            self._pools[k], self._started[k] = self._new_pool(), False
            self.replaced += 1

        return schedule(jobs, self.workers, self._submit, wait_any, collect, replace, self, progress,
                        noun="worker", hint="run with optimiser.workers=1 to see why")

    def close(self, keep_cluster: bool = False) -> None:
        for pool in self._pools:  # every worker told first, then waited for: they exit side by side
            pool.shutdown(wait=False, cancel_futures=True)
        for pool in self._pools:
            pool.shutdown(wait=True)


class WorkerDied(Exception):
    """The worker (process, actor) running a job died: the job is not to blame yet."""


def schedule(jobs: list[EvalJob], workers: int, submit, wait_any, collect, replace, evaluator, progress: str | None,
             noun: str, hint: str) -> list:
    """The scheduling of every multi-worker evaluator: each of ``workers`` slots runs one job at a
    time (``submit(k, job)`` -> a handle; ``wait_any(handles)`` -> the finished ones; ``collect(h)``
    -> the outcome, raising ``WorkerDied`` or the job's own exception), so a death names its job:
    ``replace(k)`` gives the slot a new worker and the job runs again, up to the evaluator's
    ``max_retries``, then it is the task's failed outcome; a job that raised is a failed outcome
    at once. Deaths before any job finished, one per try on every slot, mean the workers cannot
    build their world: the evaluator is closed and that is one line."""
    spec, max_retries = evaluator.spec, evaluator.max_retries
    results: list = [None] * len(jobs)
    tries = [0] * len(jobs)
    queue = deque(range(len(jobs)))
    running: dict = {}  # handle -> (job index, slot)
    free = list(range(workers))
    finished_any, deaths = False, 0
    with progress_bar(len(jobs), progress) as bar:
        while queue or running:
            while queue and free:
                k, i = free.pop(), queue.popleft()
                running[submit(k, jobs[i])] = (i, k)
            for handle in wait_any(list(running)):
                i, k = running.pop(handle)
                free.append(k)
                try:
                    results[i], finished_any = collect(handle), True
                except WorkerDied:
                    deaths += 1
                    replace(k)
                    tries[i] += 1
                    if not finished_any and deaths >= max_retries * workers:
                        evaluator.close()
                        raise NaoLabError(f"the {noun}s die before finishing any trial ({deaths} deaths): they cannot "
                                          f"build their world ({hint})") from None
                    if tries[i] < max_retries:
                        log.warning("a %s died running the trial with seed %d (%d of %d): re-running it on a new one",
                                    noun, jobs[i].seed, tries[i], max_retries)
                        queue.appendleft(i)
                        continue
                    log.error("the trial with seed %d killed its %s %d times: scored as failed", jobs[i].seed, noun, tries[i])
                    results[i] = tasks.failed_outcome(spec.task)
                except Exception as err:  # the job raised in its worker
                    results[i] = raised_outcome(spec, err, f"the trial with seed {jobs[i].seed}")
                bar.update(1)
    return results


class _NoBar:
    def __enter__(self) -> "_NoBar":
        return self

    def __exit__(self, *exc) -> None:
        pass

    def update(self, n: int) -> None:
        pass


class Bar(tqdm):
    """tqdm, whose bar an interrupt may catch half-built (a Ctrl-C or SIGTERM inside its
    constructor): tqdm's ``__del__`` then fails at the interpreter's exit and prints a traceback
    after the run's one line (seen in tests/test_processes.py). A half-built bar has nothing to close.
    No monitor thread either: tqdm's (which only retunes how often a bar redraws) could be caught
    joining at a SIGTERM's exit and print its traceback after the run's one line (seen there too)."""

    monitor_interval = 0

    def __del__(self) -> None:
        try:
            super().__del__()
        except AttributeError:  # an attribute the interrupted constructor never set
            pass


def progress_bar(total: int, unit: str | None):
    """A progress bar over ``total`` jobs (tqdm, on stderr) named ``unit``, or nothing; use it in a
    ``with``: a bar left open by an interrupt is closed by tqdm's ``__del__`` at the interpreter's
    exit, which can fail there and print a traceback after the run's one line."""
    if unit is None:
        return _NoBar()
    return Bar(total=total, desc=unit, unit="trial", dynamic_ncols=True, leave=True)


def machine_cores() -> int:
    """The cores this process may run on (a Slurm or container allocation, not the whole node)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


