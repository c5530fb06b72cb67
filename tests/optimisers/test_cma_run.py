"""The CMA-ES run: its files, NaN handling, and resume giving exactly the uninterrupted result."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from nao_lab.config import preset
from nao_lab.optimisers.cma_es import CmaRun, CmaSettings
from nao_lab.stats import wilson_interval
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.robot import build_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.getup import GetUpSettings

R = build_robot(0)
SPEC = WorldSpec(0, preset("sim", "pybullet_fast"), RefereeSettings(), ServerSettings(noise_command=0.05),
                 GetUpSettings(fall="back", timeout=1.5, still_time=0.3))


def _run(out, generations, resume=None):
    ev = SerialEvaluator(SPEC)
    settings = CmaSettings(popsize=4, sigma0=0.3, seed=3, max_generations=generations, trials=2,
                           checkpoint_every=1, summary_trials=4)
    run = CmaRun(SlotEncoding(R, 1, symmetric=True, delta_max=0.3), ev, settings, out, R, deterministic=False)
    try:
        return run.run(resume)
    finally:
        ev.close()


def _rows(path):
    with open(path) as fh:
        return [{k: v for k, v in r.items() if k != "wall_time"} for r in csv.DictReader(fh)]


def test_resume_continues_to_exactly_the_uninterrupted_result(tmp_path):
    whole = _run(tmp_path / "whole", 3)
    _run(tmp_path / "split", 1)
    resumed = _run(tmp_path / "split", 3, resume=CmaRun.load_checkpoint(tmp_path / "split"))
    assert _rows(tmp_path / "whole" / "generations.csv") == _rows(tmp_path / "split" / "generations.csv")
    assert (tmp_path / "whole" / "best.xml").read_text() == (tmp_path / "split" / "best.xml").read_text()
    assert whole.best_fitness == resumed.best_fitness and resumed.total_generations == 3
    for name in ("best.xml", "best_fcp.xml", "summary.json", "checkpoint.pkl"):
        assert (tmp_path / "whole" / name).exists()
    assert len(_rows(tmp_path / "whole" / "generations.csv")) == 3


def test_wilson_interval():
    """Against the interval's definition, worked out another way: the p whose normal test at z
    just accepts the observed share, |k/n - p| = z sqrt(p (1 - p) / n), the roots of a quadratic."""
    z = 1.959964
    for k, n in ((200, 200), (50, 100), (193, 200), (0, 7)):
        q = k / n
        roots = sorted(np.roots([1 + z * z / n, -(2 * q + z * z / n), q * q]).real)
        assert wilson_interval(k, n) == pytest.approx((max(0.0, roots[0]), min(1.0, roots[1])), abs=1e-9), (k, n)
    assert wilson_interval(200, 200)[0] == pytest.approx(0.98115, abs=1e-5)  # the README's "at least 98.1%"


def test_a_checkpoint_of_another_search_space_or_population_is_refused(tmp_path):
    import pytest

    from nao_lab.errors import NaoLabError

    _run(tmp_path / "r", 1)
    checkpoint = CmaRun.load_checkpoint(tmp_path / "r")
    settings = CmaSettings(popsize=4, sigma0=0.3, seed=3, max_generations=2, trials=2)
    other = CmaRun(SlotEncoding(R, 2, symmetric=True), None, settings, tmp_path / "o", R, deterministic=False)
    with pytest.raises(NaoLabError, match="the checkpoint searches 11 parameters, this config 22"):
        other.check_checkpoint(checkpoint)
    bigger = CmaRun(SlotEncoding(R, 1, symmetric=True), None, CmaSettings(popsize=8), tmp_path / "b", R, False)
    with pytest.raises(NaoLabError, match="popsize is 4, this config's 8"):
        bigger.check_checkpoint(checkpoint)


def test_a_spent_budget_runs_no_generation_and_the_checkpoint_says_finished(tmp_path):
    _run(tmp_path / "r", 2)
    state = CmaRun.load_checkpoint(tmp_path / "r")["state"]
    assert state.finished and state.stop == "max_generations=2" and state.generation == 2
    again = _run(tmp_path / "r", 2, resume=CmaRun.load_checkpoint(tmp_path / "r"))  # killed in its summary, say
    assert again.total_generations == 2 and len(_rows(tmp_path / "r" / "generations.csv")) == 2
    none = _run(tmp_path / "zero", 0)
    assert none.total_generations == 0 and _rows(tmp_path / "zero" / "generations.csv") == []


def test_a_full_disk_stops_the_run_in_one_line_and_the_last_checkpoint_resumes(tmp_path, monkeypatch):
    import pytest

    from nao_lab.errors import NaoLabError
    from nao_lab.optimisers import checkpoints

    whole = _run(tmp_path / "whole", 3)
    real, calls = checkpoints.save, []

    def full_at_the_third(path, blob):
        calls.append(path)
        if len(calls) == 3:  # generation 3's checkpoint: the disk is full
            raise NaoLabError(f"{path}: cannot write the checkpoint (No space left on device)")
        real(path, blob)

    monkeypatch.setattr(checkpoints, "save", full_at_the_third)
    with pytest.raises(NaoLabError, match="No space left on device"):
        _run(tmp_path / "full", 3)
    monkeypatch.setattr(checkpoints, "save", real)
    checkpoint = CmaRun.load_checkpoint(tmp_path / "full")
    assert checkpoint["state"].generation == 2  # the last good one
    resumed = _run(tmp_path / "full", 3, resume=checkpoint)
    assert resumed.best_fitness == whole.best_fitness
    assert _rows(tmp_path / "whole" / "generations.csv") == _rows(tmp_path / "full" / "generations.csv")
