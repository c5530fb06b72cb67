"""Evaluators: the same jobs give the same outcomes serially, in workers, and after a crash."""

from __future__ import annotations

import logging
import math
import os
import signal
import threading
import time
from dataclasses import dataclass

import pytest

from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.config import preset
from nao_lab.optimisers.evaluator import EvalJob, ProcessEvaluator, SerialEvaluator, WorldSpec
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.getup import GetUpSettings

SPEC = WorldSpec(0, preset("sim", "pybullet_fast"), RefereeSettings(), ServerSettings(noise_command=0.05),
                 GetUpSettings(fall="back", timeout=2.0, still_time=0.3))
JOBS = [EvalJob(SlotBehaviour((Slot(0.2 + 0.05 * k, {"llj3": 10.0 * k, "rlj3": 10.0 * k}),)), seed=k) for k in range(6)]


def test_workers_and_serial_agree():
    serial = SerialEvaluator(SPEC)
    expected = serial.evaluate(JOBS)
    serial.close()
    assert len({o.final_height for o in expected}) > 1  # the jobs differ
    pool = ProcessEvaluator(SPEC, workers=2)
    try:
        assert pool.evaluate(JOBS) == expected
        assert pool.evaluate(list(reversed(JOBS))) == list(reversed(expected))
    finally:
        pool.close()


def test_a_killed_worker_is_replaced_and_its_jobs_rerun():
    serial = SerialEvaluator(SPEC)
    expected = serial.evaluate(JOBS * 10)
    serial.close()
    pool = ProcessEvaluator(SPEC, workers=2)
    try:
        pool.evaluate(JOBS[:2])  # workers up

        def kill_one():
            time.sleep(0.05)
            pid = next(iter(pool._pools[0]._processes))
            os.kill(pid, signal.SIGKILL)

        killer = threading.Thread(target=kill_one)
        killer.start()
        got = pool.evaluate(JOBS * 10)  # about 2 s of work: the kill lands in the middle
        killer.join()
        assert got == expected
        assert pool.replaced >= 1
    finally:
        pool.close()


@dataclass(frozen=True)
class Crashing(SlotBehaviour):
    """A behaviour whose episode kills the process that plays it (a segfault, the OOM killer)."""

    def cycles(self, cycle: float) -> int:
        os._exit(3)


@dataclass(frozen=True)
class Raising(SlotBehaviour):
    """A behaviour whose episode raises (a bug, a bad value deep in a task)."""

    def cycles(self, cycle: float) -> int:
        raise RuntimeError("boom in the episode")


def test_three_deaths_in_one_generation_fail_only_the_culprit(caplog):
    serial = SerialEvaluator(SPEC)
    expected = serial.evaluate(JOBS)
    serial.close()
    bad = EvalJob(Crashing((Slot(0.2, {}),)), seed=99)
    jobs = [JOBS[0], bad, JOBS[1], JOBS[2], JOBS[3], JOBS[4], JOBS[5]]
    pool = ProcessEvaluator(SPEC, workers=2, max_retries=3)
    try:
        with caplog.at_level(logging.WARNING, logger="nao_lab"):
            got = pool.evaluate(jobs)
    finally:
        pool.close()
    assert got[0] == expected[0] and got[2:] == expected[1:]  # the others as if nothing happened
    assert got[1].sim_failed and math.isnan(got[1].fitness)
    assert pool.replaced == 3 and "the trial with seed 99 killed its worker 3 times" in caplog.text


@pytest.mark.parametrize("evaluator", ["serial", "workers"])
def test_a_job_that_raises_is_its_own_failed_trial_and_the_rest_go_on(caplog, evaluator):
    jobs = [JOBS[0], EvalJob(Raising((Slot(0.2, {}),)), seed=7), JOBS[1]]
    ev = SerialEvaluator(SPEC) if evaluator == "serial" else ProcessEvaluator(SPEC, workers=2)
    try:
        with caplog.at_level(logging.ERROR, logger="nao_lab"):
            got = ev.evaluate(jobs)
    finally:
        ev.close()
    assert not got[0].sim_failed and not got[2].sim_failed and got[1].sim_failed
    assert "the trial with seed 7 raised RuntimeError" in caplog.text and "boom in the episode" in caplog.text


def test_workers_are_capped_at_the_cores(caplog):
    with caplog.at_level(logging.WARNING, logger="nao_lab"):
        pool = ProcessEvaluator(SPEC, workers=1000)
    try:
        assert pool.workers == (os.cpu_count() or 1) and "1000 workers asked for" in caplog.text
    finally:
        pool.close()


def test_a_progress_bar_an_interrupt_caught_half_built_closes_silently():
    """A Ctrl-C or SIGTERM inside tqdm's constructor leaves a bar without its attributes; tqdm's
    own __del__ then raises at exit (a traceback after the run's one line), nao-lab's does not."""
    from tqdm import tqdm

    from nao_lab.optimisers.evaluator import Bar

    with pytest.raises(AttributeError):
        tqdm.__new__(tqdm).__del__()
    Bar.__new__(Bar).__del__()
    import io

    out = io.StringIO()
    with Bar(total=2, file=out) as bar:  # a whole bar still works
        bar.update(2)
    assert bar.n == 2 and "2/2" in out.getvalue()
