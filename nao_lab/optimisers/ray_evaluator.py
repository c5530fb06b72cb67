"""``optimiser.evaluator=ray``: candidates evaluated on Ray actors, each owning one world.

The same contract as ``ProcessEvaluator`` (nao_lab/optimisers/evaluator.py): jobs in, the
task's outcome records out, in order, whatever ran where. Each actor builds its world once and
is given one job at a time, so an actor that dies (its node lost, killed, out of memory) names
its job: a new actor replaces it and only that job runs again, up to ``max_retries`` deaths,
after which it is the task's failed outcome. A job that raises is a failed outcome at once, the
remote traceback in the log.

``address`` joins a running cluster (``ray start --head`` on one machine, ``ray start
--address=<head>:6379`` on the others; nao-lab must be installed on every node); without one a
local Ray starts with this machine's cores. Workers: ``optimiser.workers`` (0: every CPU the
cluster has).
"""

from __future__ import annotations

import logging
import os
import sys

from nao_lab.errors import NaoLabError
from nao_lab.optimisers.evaluator import EvalJob, WorkerDied, WorldSpec, build_task, machine_cores, run_job_in_worker, schedule

log = logging.getLogger("nao_lab")
_OWN_RAY = False  # this process started the local Ray it is connected to (and shuts it down)


class _World:
    """A Ray actor's body: one world and its task."""

    def __init__(self, spec: WorldSpec) -> None:
        self.task = build_task(spec)

    def pid(self) -> int:
        return os.getpid()

    def run(self, job: EvalJob):
        return run_job_in_worker(self.task, job)


def _reachable(address: str, timeout: float = 5.0) -> None:
    """A cluster head at ``host:port`` (or ``ray://host:port``) that answers, or one line saying it does not."""
    import socket

    host, _, port = address.split("://")[-1].rpartition(":")
    try:
        with socket.create_connection((host or "127.0.0.1", int(port)), timeout=timeout):
            pass
    except (OSError, ValueError) as err:
        raise NaoLabError(f"optimiser.ray_address={address}: no Ray cluster answers there "
                          f"({getattr(err, 'strerror', None) or err}); start one with `ray start --head`, or leave "
                          "ray_address null for a local Ray") from None


class RayEvaluator:
    """``workers`` Ray actors (one CPU each), one world each, one job each at a time."""

    def __init__(self, spec: WorldSpec, workers: int, address: str | None = None, max_retries: int = 3) -> None:
        import ray

        self.spec, self.max_retries, self.replaced = spec, max_retries, 0
        global _OWN_RAY
        if not ray.is_initialized():
            self._init(ray, address)
            _OWN_RAY = True
        cpus = int(ray.cluster_resources().get("CPU", 0))
        if cpus < 1:
            raise NaoLabError(f"the Ray cluster{' at ' + address if address else ''} has no CPU to run worlds on")
        if workers > cpus:
            log.warning("%d workers asked for, the Ray cluster has %d CPUs: %d workers", workers, cpus, cpus)
        self.workers = min(workers, cpus) if workers > 0 else cpus
        self._actor = ray.remote(num_cpus=1, max_restarts=0)(_World)
        self._actors = [self._actor.remote(spec) for _ in range(self.workers)]

    @staticmethod
    def _init(ray, address: str | None) -> None:
        # the driver's import path for the workers (so a test's or a script's modules unpickle there)
        env = {"PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
        kwargs = dict(include_dashboard=False, log_to_driver=False, logging_level=logging.WARNING,
                      runtime_env={"env_vars": env})
        if address and address != "auto":
            _reachable(address)  # Ray itself retries an unreachable head for minutes
        try:
            if address:
                ray.init(address=address, **kwargs)
            else:
                ray.init(num_cpus=machine_cores(), **kwargs)
        except (ConnectionError, RuntimeError, ValueError) as err:
            where = f"optimiser.ray_address={address}" if address else "a local Ray"
            raise NaoLabError(f"{where}: Ray could not start or connect ({str(err).splitlines()[0]})") from None

    def pids(self) -> list[int]:
        """The actors' process ids (a test kills one)."""
        import ray

        return ray.get([a.pid.remote() for a in self._actors])

    def evaluate(self, jobs: list[EvalJob], progress: str | None = None) -> list:
        import ray
        from ray.exceptions import RayActorError

        def submit(k: int, job: EvalJob):
            return self._actors[k].run.remote(job)

        def wait_any(refs):
            return ray.wait(refs, num_returns=1)[0]

        def collect(ref):
            try:
                return ray.get(ref)  # a job that raised raises here (RayTaskError, with the remote traceback)
            except RayActorError:  # the actor died running this job
                raise WorkerDied from None

        def replace(k: int) -> None:
            self._actors[k] = self._actor.remote(self.spec)
            self.replaced += 1

        return schedule(jobs, self.workers, submit, wait_any, collect, replace, self, progress,
                        noun="Ray actor", hint="run with optimiser.evaluator=process to see why")

    def close(self, keep_cluster: bool = False) -> None:
        global _OWN_RAY
        import ray

        for a in self._actors:
            try:
                ray.kill(a)
            except Exception:  # already gone
                pass
        self._actors = []
        if _OWN_RAY and not keep_cluster and ray.is_initialized():
            ray.shutdown()
            _OWN_RAY = False
