"""optimiser.evaluator=ray: the same outcomes and the same CMA-ES result as the process pool, and a
lost actor replaced with only its job run again. A local Ray with this machine's CPUs (2 here)."""

from __future__ import annotations

import csv
import os
import signal
import threading
import time

import pytest

from nao_lab.optimisers.evaluator import SerialEvaluator
from tests.optimisers.test_evaluator import JOBS, SPEC
from tests.test_cli import TINY, _run

pytest.importorskip("ray")


@pytest.fixture
def ray_evaluator():  # its local Ray ends with its test: a later test's Ray does not start beside it
    from nao_lab.optimisers.ray_evaluator import RayEvaluator

    ev = RayEvaluator(SPEC, workers=2)
    yield ev
    ev.close()


def test_ray_actors_give_the_pools_outcomes_and_survive_a_killed_actor(ray_evaluator):
    serial = SerialEvaluator(SPEC)
    expected = serial.evaluate(JOBS * 16)  # about 2.5 s of work on two actors: the kill lands inside it
    serial.close()
    assert ray_evaluator.evaluate(JOBS) == expected[:len(JOBS)]
    victim = ray_evaluator.pids()[0]

    def kill_one():
        time.sleep(0.3)
        os.kill(victim, signal.SIGKILL)

    killer = threading.Thread(target=kill_one)
    killer.start()
    got = ray_evaluator.evaluate(JOBS * 16)  # the kill lands mid-generation
    killer.join()
    assert got == expected
    assert ray_evaluator.replaced >= 1 and victim not in ray_evaluator.pids()


def _rows(path):
    with path.open() as fh:
        return [{k: v for k, v in r.items() if k != "wall_time"} for r in csv.DictReader(fh)]


def test_a_cma_run_on_ray_is_the_run_on_the_pool(tmp_path):
    # generations, not wall time, bound both runs (a loaded machine would cut one short)
    # one generation and two summary trials: Ray's start is most of the time, the rest adds no check
    common = [*[a for a in TINY if not a.startswith(("optimiser.workers", "optimiser.max_wall_time",
                                                     "optimiser.max_generations", "optimiser.summary_trials"))],
              "optimiser.workers=2", "optimiser.seed=3", "optimiser.max_wall_time=0", "optimiser.max_generations=1",
              "optimiser.summary_trials=2"]
    pool = _run(tmp_path / "pool", "task=getup", *common)
    ray = _run(tmp_path / "ray", "task=getup", *common, "optimiser.evaluator=ray")
    assert pool.returncode == 0, pool.stderr
    assert ray.returncode == 0, ray.stderr
    assert _rows(tmp_path / "ray" / "generations.csv") == _rows(tmp_path / "pool" / "generations.csv")
    strip = lambda p: [ln for ln in p.read_text().splitlines() if "<behavior" not in ln]  # noqa: E731
    assert strip(tmp_path / "ray" / "result.xml") == strip(tmp_path / "pool" / "result.xml")


def test_an_unreachable_cluster_is_one_line(tmp_path):
    out = _run(tmp_path, "task=getup", *TINY, "optimiser.evaluator=ray", "optimiser.ray_address=127.0.0.1:1")
    assert out.returncode == 2 and "optimiser.ray_address=127.0.0.1:1" in out.stderr + out.stdout
    assert "Traceback" not in out.stderr
