"""Issue 26, item 1's proof: a fifth task, added by one module (``tests/tasks/squat_task.py``)
and one conf file (``tests/conf/task/squat.yaml``), runs under CMA-ES, PPO, evaluate, replay and
summarise with no other edit of nao-lab: every path reaches it through its ``TaskKind``."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from nao_lab.experiment import run_experiment
from tests.conftest import ROOT

CONF = f"hydra.searchpath=[file://{ROOT / 'tests' / 'conf'}]"
SQUAT = ["task=squat", CONF, "sim=pybullet_fast"]
CMA = ["optimiser.max_generations=2", "optimiser.popsize=4", "optimiser.trials=1", "optimiser.workers=1",
       "optimiser.summary_trials=3", "behaviour.slots=2", "behaviour.init_file=null", "evaluate.workers=1"]


def _in(tmp_path, monkeypatch, compose, name: str, *overrides: str):
    """Run ``overrides`` in their own directory of ``tmp_path`` (a run writes where it runs)."""
    d = tmp_path / name
    d.mkdir()
    monkeypatch.chdir(d)
    return run_experiment(compose(*SQUAT, *overrides)), d


def test_a_task_of_one_module_and_one_conf_file_runs_everywhere(tmp_path, monkeypatch, compose):
    # CMA-ES: a search of the squat's slots, its result judged in fresh trials by the squat's figures
    _, run = _in(tmp_path, monkeypatch, compose, "cma", *CMA)
    summary = json.loads((run / "summary.json").read_text())
    assert summary["trials"] == 3 and summary["depth_mean"] is not None and summary["total_generations"] == 2
    assert 'task.name="squat"' in (run / "result.xml").read_text()
    # evaluate and replay the result: the file records its task
    depth, ev = _in(tmp_path, monkeypatch, compose, "evaluate", "mode=evaluate", f"behaviour.file={run / 'result.xml'}",
                    "evaluate.trials=3", "evaluate.workers=1")
    evaluation = json.loads((ev / "evaluation.json").read_text())
    assert evaluation["task"]["name"] == "squat" and depth == evaluation["depth_mean"]
    _, rep = _in(tmp_path, monkeypatch, compose, "replay", "mode=replay", f"behaviour.file={run / 'result.xml'}",
                 )
    assert json.loads((rep / "replay.json").read_text())["episodes"] and (rep / "recording.rrd").stat().st_size > 0
    # PPO: a policy trained on the squat's episode, then evaluated as a behaviour
    _, ppo = _in(tmp_path, monkeypatch, compose, "ppo", "optimiser=ppo", "optimiser.frames_per_batch=128",
                 "optimiser.total_frames=256", "optimiser.envs_per_worker=2", "optimiser.epochs=1", "optimiser.workers=1",
                 "optimiser.eval_every=1", "optimiser.eval_episodes=2", "optimiser.summary_trials=2",
                 "optimiser.logger=none", "evaluate.workers=1")
    assert json.loads((ppo / "summary.json").read_text())["depth_mean"] is not None
    _, pe = _in(tmp_path, monkeypatch, compose, "policy", "mode=evaluate", "behaviour=neural",
                f"behaviour.checkpoint={ppo / 'policy.pt'}", "evaluate.trials=2", "evaluate.workers=1")
    assert json.loads((pe / "evaluation.json").read_text())["trials"] == 2


def test_a_grid_of_the_fifth_task_is_summarised_by_its_figures(tmp_path):
    """From the command line, as a user runs it: a multirun grid (the module imported in each job
    by the ``modules`` its conf file names), then mode=summarise with the squat's column."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))  # the tests' module, importable where the grid runs
    sweep = tmp_path / "grid"
    cli = [sys.executable, "-m", "nao_lab.cli"]
    r = subprocess.run([*cli, "-m", *SQUAT, *CMA, "optimiser.seed=1,2", "hydra.launcher.n_jobs=1",
                        f"hydra.sweep.dir={sweep}"], capture_output=True, text=True, env=env, cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    r = subprocess.run([*cli, "mode=summarise", f"summarise.dir={sweep}", CONF, "task=squat",
                        f"hydra.run.dir={tmp_path / 'summary'}"], capture_output=True, text=True, env=env, cwd=tmp_path,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    table = (sweep / "summary.md").read_text()
    assert "depth (m)" in table and "time to stand" not in table


@pytest.mark.parametrize("bad", ["modules=[no_such.module]"])
def test_a_module_that_cannot_be_imported_is_one_line(tmp_path, bad):
    r = subprocess.run([sys.executable, "-m", "nao_lab.cli", bad, "mode=check", f"hydra.run.dir={tmp_path}"],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 2 and "modules: cannot import no_such.module" in r.stdout + r.stderr
    assert "Traceback" not in r.stdout + r.stderr
