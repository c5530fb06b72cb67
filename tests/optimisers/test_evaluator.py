"""Evaluators: the same jobs give the same outcomes serially, in workers, and after a crash."""

from __future__ import annotations

import os
import signal
import threading
import time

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
            pid = next(iter(pool._pool._processes))
            os.kill(pid, signal.SIGKILL)

        killer = threading.Thread(target=kill_one)
        killer.start()
        got = pool.evaluate(JOBS * 10)  # about 2 s of work: the kill lands in the middle
        killer.join()
        assert got == expected
        assert pool.replaced >= 1
    finally:
        pool.close()
