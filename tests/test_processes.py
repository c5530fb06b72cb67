"""Real processes, real signals: no worker outlives a killed run, every phase says what it left,
and a run interrupted in its summary resumes to exactly the uninterrupted result."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from tests.conftest import ROOT, cli_run, once_per_session

NAO_LAB = [sys.executable, "-m", "nao_lab.cli"]
RUN = ["optimiser.popsize=4", "optimiser.workers=2", "task.timeout=1.5", "task.still_time=0.3", "sim=pybullet_fast",
       "optimiser.max_wall_time=0", "optimiser.checkpoint_every=1"]


def _start(run_dir: Path, *args: str) -> subprocess.Popen:
    return subprocess.Popen([*NAO_LAB, f"hydra.run.dir={run_dir}", *RUN, *args], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def _until(predicate, timeout: float = 120.0) -> None:
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError("timed out waiting")


def _workers(proc: subprocess.Popen) -> list[psutil.Process]:
    try:
        return psutil.Process(proc.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []


def _all_gone(procs: list[psutil.Process], timeout: float = 10.0) -> list[psutil.Process]:
    """The processes still alive (zombies reaped by init count as gone) after ``timeout`` seconds."""
    _, alive = psutil.wait_procs(procs, timeout=timeout)
    return [p for p in alive if p.is_running() and p.status() != psutil.STATUS_ZOMBIE]


def _log(run_dir: Path) -> str:
    path = run_dir / "nao-lab.log"
    return path.read_text() if path.exists() else ""


@pytest.mark.parametrize("phase", ["start-up", "summary"])
def test_a_run_killed_outright_leaves_no_worker_behind(tmp_path, phase):
    proc = _start(tmp_path, "optimiser.max_generations=1", "optimiser.summary_trials=40")
    if phase == "start-up":  # the workers exist, still importing their world
        _until(lambda: len(_workers(proc)) >= 2)
    else:
        _until(lambda: "summary:" in _log(tmp_path) and len(_workers(proc)) >= 2)
    workers = _workers(proc)
    proc.kill()  # kill -9: nothing runs in the run's process any more
    proc.communicate(timeout=30)
    assert workers and _all_gone(workers) == []


def test_ctrl_c_during_start_up_is_one_line_and_no_worker_traceback(tmp_path):
    proc = _start(tmp_path, "optimiser.max_generations=50")
    _until(lambda: len(_workers(proc)) >= 2)
    workers = _workers(proc)
    import os

    os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does: the whole foreground group
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err[-3000:]
    assert "Traceback" not in out + err
    assert "interrupted: checkpoint of generation" in out + err
    assert _all_gone(workers) == []


def _rows(path: Path) -> list[dict]:
    with path.open() as fh:
        return [{k: v for k, v in r.items() if k != "wall_time"} for r in csv.DictReader(fh)]


def _summary(run_dir: Path) -> dict:
    return {k: v for k, v in json.loads((run_dir / "summary.json").read_text()).items() if k != "wall_time"}


SUMMARY_RUN = ("optimiser.max_generations=2", "optimiser.summary_trials=30")


@pytest.fixture(scope="module")
def whole(tmp_path_factory) -> Path:
    """The uninterrupted run the interrupted ones are compared with (run once a session: the same
    args, the same result)."""
    def make(run_dir: Path) -> None:
        assert _start(run_dir, *SUMMARY_RUN).wait(timeout=300) == 0

    return once_per_session(tmp_path_factory, "uninterrupted-run", make)


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGKILL"])
def test_a_run_stopped_in_its_summary_resumes_to_the_uninterrupted_result(tmp_path, sig, whole):
    cut = _start(tmp_path / "cut", *SUMMARY_RUN)
    _until(lambda: "summary:" in _log(tmp_path / "cut"))
    cut.send_signal(getattr(signal, sig))
    out, err = cut.communicate(timeout=60)
    if sig == "SIGTERM":
        assert cut.returncode == 130 and "Traceback" not in out + err
        assert "interrupted during the summary" in _log(tmp_path / "cut") and "resume with resume=" in _log(tmp_path / "cut")
    assert not (tmp_path / "cut" / "summary.json").exists()
    again = cli_run([f"resume={tmp_path / 'cut'}"], timeout=300)  # no signal for this one: a fork of the imported CLI
    assert again.returncode == 0, again.stderr[-3000:]
    assert _rows(whole / "generations.csv") == _rows(tmp_path / "cut" / "generations.csv")  # no extra generation
    assert _summary(whole) == _summary(tmp_path / "cut")
    assert (whole / "result.xml").read_text() == (tmp_path / "cut" / "result.xml").read_text()


def test_an_interrupt_in_the_first_generation_resumes_to_the_uninterrupted_result(tmp_path, whole):
    """SIGTERM while generation 1 is evaluated (its workers still starting): before the fix the
    checkpoint of generation 0 could not be resumed (pycma's data files were not there yet)."""
    for attempt in range(3):  # the window is the workers' start-up: a second or two
        cut = tmp_path / f"cut{attempt}"
        proc = _start(cut, *SUMMARY_RUN)
        _until(lambda: (cut / "generations.csv").exists())
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
        assert proc.returncode == 130 and "Traceback" not in out + err
        if "checkpoint of generation 0" in _log(cut):
            break
    else:
        pytest.fail("three runs finished generation 1 before the signal: no interrupt landed in it")
    again = cli_run([f"resume={cut}"], timeout=300)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "Traceback" not in again.stdout + again.stderr
    assert _rows(whole / "generations.csv") == _rows(cut / "generations.csv")
    assert _summary(whole) == _summary(cut)
    assert (whole / "result.xml").read_text() == (cut / "result.xml").read_text()


def test_a_grids_jobs_stop_and_checkpoint_when_its_launcher_is_killed(tmp_path):
    """kill -9 of the nao-lab process running a -m grid: its joblib job processes notice, stop as
    if interrupted (a checkpoint each) and exit, rather than running on unseen."""
    sweep = tmp_path / "grid"
    proc = subprocess.Popen([*NAO_LAB, "-m", *[a for a in RUN if "workers" not in a], "optimiser.max_generations=10000",
                             "behaviour.slots=2,3", "behaviour.init_file=null", "hydra.launcher.n_jobs=2",
                             f"hydra.sweep.dir={sweep}"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        _until(lambda: all((sweep / str(n) / "checkpoint.pkl").exists() for n in (0, 1)))
        jobs = _workers(proc)
        assert jobs
        proc.kill()
        proc.wait()
        gone, alive = psutil.wait_procs(jobs, timeout=30)
        assert not alive, [p.cmdline()[:3] for p in alive]
        for n in (0, 1):
            log = (sweep / str(n) / "nao-lab.log").read_text()
            assert "the grid's launcher" in log and "interrupted: checkpoint of generation" in log
    finally:
        for p in _workers(proc):
            p.kill()
