"""The command line: every config option composes, errors are one line, the modes run."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT, cli_run

NAO_LAB = [sys.executable, "-m", "nao_lab.cli"]
GROUPS = {g: sorted(p.stem for p in (ROOT / "conf" / g).glob("*.yaml")) for g in ("robot", "sim", "server", "referee")}
PLAIN_GROUPS = {g: sorted(p.stem for p in (ROOT / "conf" / g).glob("*.yaml"))
                for g in ("task", "reward", "behaviour", "optimiser", "experiment")}


def _run(tmp_path: Path, *args: str, timeout: float = 600):
    return cli_run([f"hydra.run.dir={tmp_path}", *args], timeout=timeout)  # a hang fails the test, not the suite


def test_every_key_has_a_comment():
    for path in (ROOT / "conf").rglob("*.yaml"):
        for n, line in enumerate(path.read_text().splitlines(), 1):
            stripped = line.strip()
            if not stripped or stripped.startswith("#") or stripped.startswith("- ") or stripped.endswith(":"):
                continue
            assert "#" in line, f"{path.relative_to(ROOT)}:{n} has no comment: {line!r}"


def test_check_mode_prints_the_robot_and_runs(tmp_path):
    out = _run(tmp_path, "mode=check", "check.cycles=20")
    assert out.returncode == 0, out.stderr
    text = out.stdout + out.stderr
    assert "4.6071 kg" in text and "llj4" in text and "passive episode" in text


def test_demo_mode_writes_its_summary(tmp_path):
    out = _run(tmp_path, "mode=demo", "demo.seconds=0.4", "robot=nao2")
    assert out.returncode == 0, out.stderr
    summary = json.loads((tmp_path / "demo.json").read_text())
    assert summary["robot_type"] == 2 and summary["cycles"] == 20 and not summary["sim_failed"]


def test_help_lists_the_groups(tmp_path):
    out = _run(tmp_path, "--help")
    assert out.returncode == 0
    for group in list(GROUPS) + list(PLAIN_GROUPS):
        assert f"{group}:" in out.stdout


MISTAKES = [
    (["robot=nao7"], "Could not find 'robot/nao7'; available options in 'robot': k1, nao0, nao1, nao2, nao3, nao4, t1"),
    (["mode=dance"], "mode: Invalid value 'dance', expected one of [run, evaluate, check, demo, replay, summarise]"),
    (["referee.mode=gentle"], "Invalid value 'gentle', expected one of [penetration, simspark]"),
    (["sim.time_step=0.003"], "must divide the control cycle"),
    (["sim.bogus=1"], "sim.bogus: Key 'bogus' not in 'PybulletSettings'; keys of sim: engine, cycle, time_step"),
    (["task.fall=sideways"], "Invalid value 'sideways', expected one of [back, front, either]"),
    (["task.after_move=slowly", "mode=evaluate", "behaviour.file=x.xml"], "Invalid value 'slowly', expected one of [harmonised, direct, fcp]"),
    (["sim.drag=sometimes"], "Invalid value 'sometimes', expected one of [bodies, lumped, off]"),
    (["optimiser.sigma0=0"], "optimiser.sigma0=0.0 must be in (0.0, 1.0]"),
    (["evaluate.trials=0", "mode=evaluate", "behaviour.file=x.xml"], "evaluate.trials=0 must be in [1, 1000000]"),
    (["task.timeout=-1"], "task.timeout=-1.0 must be in (0.0, 600.0]"),
    (["server.blowup_speed=-1"], "server.blowup_speed=-1.0 must be > 0.0"),
    (["sim.time_step=0"], "sim.time_step=0.0 and sim.cycle=0.02 must be > 0"),
    (["sim.time_step=abc"], "sim.time_step: Value 'abc' of type 'str' could not be converted to Float"),
    (["experiment=nope"], "Could not find 'experiment/nope'; available options in 'experiment': fcp_getup"),
    (["+optimiser.popsizee=4"], "Key 'popsizee' not in 'CmaSettings'"),
    (["sim.lateral_friction=-5"], "sim.lateral_friction=-5.0 must be >= 0"),
    (["optimiser.sigma0=-1"], "optimiser.sigma0=-1.0 must be in (0.0, 1.0]"),
    (["optimiser.workers=-3"], "optimiser.workers=-3 must be in [0, 4096]"),
    (["optimiser.summary_trials=-1"], "optimiser.summary_trials=-1 must be in [0, 1000000]"),
    (["task.timeout=0"], "task.timeout=0.0 must be in (0.0, 600.0]"),
    (["evaluate.trials=-5", "mode=evaluate", "behaviour.file=x.xml"], "evaluate.trials=-5 must be in [1, 1000000]"),
    (["evaluate.target_grid=[0,3]", "mode=evaluate", "behaviour.file=x.xml"], "evaluate.target_grid=(0, 3) must be in [1, 100]"),
    (["evaluate.target_grid=[4]", "mode=evaluate", "behaviour.file=x.xml"], "evaluate.target_grid=[4] must have 2 values"),
    (["mode=check", "check.cycles=0"], "check.cycles=0 must be in [1, 1000000]"),
    (["mode=check", "hydra.run.dir=/proc/nao-lab"], "/proc/nao-lab: the run directory cannot be made or written"),
    (["mode=evaluate", "behaviour.file=/dev/zero"], "/dev/zero: not a regular file"),
    (["mode=evaluate", "behaviour.file=/tmp"], "/tmp: not a regular file"),
    (["mode=evaluate"], "needs behaviour.file"),
    (["mode=evaluate", "behaviour.file=/nonexistent.xml"], "/nonexistent.xml: no such file"),
    (["resume=/nonexistent"], "no checkpoint.pkl"),
    (["task=kick", "reward=getup_discounted", "mode=evaluate", "behaviour.file=x.xml"], "not a kick reward"),
    (["reward=kick_distance", "mode=evaluate", "behaviour.file=x.xml"], "not a get-up reward"),
    (["task=kick", "task.ball_offset=[0.05,0.0]"], "puts the ball inside the robot's"),
    (["task=kick", "task.robot_position=[20.0,0.0]"], "is off the 30 x 20 m field"),
    (["task=kick", "reward=target_distance"], "needs task=targeted_kick"),
    # issue 25: what was a traceback or silently accepted (the ranges themselves: tests/test_config.py, in process)
    (["optimiser.seed=99999999999999999999"], "optimiser.seed=99999999999999999999 must be in [0, 4294967295]"),
    (["+optimiser.options.bogus_option=1"], "optimiser.options.bogus_option: not a pycma option"),
    (["+optimiser.options.popsize=3"], "optimiser.options.popsize: set by optimiser.popsize"),
    (["task.timeout=inf"], "task.timeout=inf must be a finite number"),
    (["behaviour.slots=2"], "behaviour.slots=2 is fewer than the 5 slots of the initial behaviour"),
    (["behaviour.init_file=experiments/kick/best_kick.xml"], "was made for task.name=kick; this run's task is getup"),
    (["mode=evaluate", "behaviour.file=experiments/kick/best_kick.xml"], "was made for task.name=kick (this run has getup)"),
    (["mode=evaluate", "task=kick", "behaviour.file=experiments/getup/best_getup_a.xml"],
     "was made for task.name=getup (this run has kick)"),
]


@pytest.mark.parametrize("args, words", MISTAKES)
def test_user_mistakes_get_a_clear_error_and_no_traceback(tmp_path, args, words):
    out = cli_run([f"hydra.run.dir={tmp_path}", *args])  # each its own CLI process (a fork: about a second)
    assert out.returncode == 2, out.stderr[-2000:]
    text = out.stderr + out.stdout
    errors = [ln for ln in text.splitlines() if "[ERROR]" in ln or ln.startswith("error:")]
    assert len(errors) == 1 and words in errors[0], text
    assert "Traceback" not in text


TINY = ["optimiser.max_generations=2", "optimiser.popsize=4", "optimiser.summary_trials=3", "optimiser.workers=1",
        "task.timeout=1.5", "task.still_time=0.3", "sim=pybullet_fast", "optimiser.max_wall_time=60"]


def test_the_getup_optimisation_runs_end_to_end_and_resumes(tmp_path):
    out = _run(tmp_path, "task=getup", "optimiser=cma", *TINY)
    assert out.returncode == 0, out.stderr
    for name in ("generations.csv", "best.xml", "best_fcp.xml", "summary.json", "checkpoint.pkl"):
        assert (tmp_path / name).exists(), name
    summary = json.loads((tmp_path / "summary.json").read_text())
    for key in ("success_rate", "success_ci95", "duration_mean", "first_success_generation", "best_generation",
                "total_generations", "fouls_mean", "wall_time"):
        assert key in summary
    assert summary["total_generations"] == 2
    # the result is whichever of the best candidate and pycma's mean did better over the fresh trials
    assert summary["result"] in ("best", "favourite") and (tmp_path / "result.xml").exists()
    other = "favourite" if summary["result"] == "best" else "best"
    assert f"{other}_figures" in summary  # the one not chosen is reported beside it
    strip = lambda text: [ln for ln in text.splitlines() if "<behavior" not in ln]  # noqa: E731  (names differ)
    assert strip((tmp_path / "result.xml").read_text()) == strip((tmp_path / f"{summary['result']}.xml").read_text())
    more = _run(tmp_path / "again", *TINY[1:], "optimiser.max_generations=3", f"resume={tmp_path}")
    assert more.returncode == 0, more.stderr
    assert json.loads((tmp_path / "summary.json").read_text())["total_generations"] == 3
    # the best behaviour can be played back
    played = _run(tmp_path / "eval", "mode=evaluate", f"behaviour.file={tmp_path / 'best.xml'}", "evaluate.trials=3",
                  "evaluate.workers=1", "sim=pybullet_fast", "task.timeout=1.5")
    assert played.returncode == 0, played.stderr
    evaluation = json.loads((tmp_path / "eval" / "evaluation.json").read_text())
    assert evaluation["trials"] == 3 and {"success_rate", "success_ci95", "duration_mean", "fouls_mean"} <= set(evaluation)


KICK_TINY = ["task=kick", "optimiser.max_generations=1", "optimiser.popsize=4", "optimiser.summary_trials=2",
             "optimiser.workers=1", "task.timeout=2.0", "sim=pybullet_fast", "behaviour.slots=2", "behaviour.symmetric=false"]


def test_the_kick_optimisation_and_evaluation_run_end_to_end(tmp_path):
    out = _run(tmp_path, *KICK_TINY)
    assert out.returncode == 0, out.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert {"distance_mean", "lateral_mean", "fall_rate", "fouls_mean", "touch_slot_counts", "total_generations"} <= set(summary)
    played = _run(tmp_path / "eval", "task=kick", "mode=evaluate", f"behaviour.file={tmp_path / 'best_fcp.xml'}",
                  "evaluate.trials=2", "evaluate.workers=1", "sim=pybullet_fast", "task.timeout=2.0")
    assert played.returncode == 0, played.stderr
    evaluation = json.loads((tmp_path / "eval" / "evaluation.json").read_text())
    assert evaluation["trials"] == 2 and {"distance_mean", "lateral_mean", "fall_rate", "fouls_mean"} <= set(evaluation)
    assert "distance" in played.stdout + played.stderr


def test_a_malformed_behaviour_file_is_one_line(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<behavior><slot delta='0.1'><move id='lleg4' angle='20'/></slot></behavior>")
    out = _run(tmp_path, "mode=evaluate", f"behaviour.file={bad}")
    assert out.returncode == 2
    assert f"{bad}:1: angle 20.0 of lleg4 is outside its range" in out.stderr + out.stdout
    assert "Traceback" not in out.stderr + out.stdout


@pytest.mark.parametrize("sig, background", [("SIGINT", False), ("SIGTERM", False), ("SIGINT", True)],
                         ids=["ctrl-c", "kill", "ctrl-c-to-a-background-job"])
def test_ctrl_c_checkpoints_and_the_run_resumes(tmp_path, sig, background):
    """Ctrl-C, a ``kill`` (SIGTERM) and SIGINT to a job that a shell started in the background
    (which starts with SIGINT ignored) all checkpoint and exit."""
    import signal
    import time

    ignore = (lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if background else None
    proc = subprocess.Popen([*NAO_LAB, f"hydra.run.dir={tmp_path}", *TINY, "optimiser.max_generations=50",
                             "optimiser.checkpoint_every=100"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=ignore)
    csv_path = tmp_path / "generations.csv"
    deadline = time.time() + 120
    while time.time() < deadline and (not csv_path.exists() or len(csv_path.read_text().splitlines()) < 3):
        time.sleep(0.2)
    proc.send_signal(getattr(signal, sig))
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err[-2000:]
    assert "interrupted: checkpoint of generation" in out + err and "Traceback" not in out + err
    assert (tmp_path / "checkpoint.pkl").exists()  # checkpoint_every=100: only Ctrl-C wrote it
    done = len(csv_path.read_text().splitlines()) - 1
    more = _run(tmp_path / "again", *TINY[1:], f"optimiser.max_generations={done + 1}", f"resume={tmp_path}")
    assert more.returncode == 0, more.stderr
    assert json.loads((tmp_path / "summary.json").read_text())["total_generations"] == done + 1


def test_the_targeted_kick_evaluates_over_a_grid_of_targets(tmp_path):
    kick = tmp_path / "kick.xml"
    kick.write_text('<behavior name="k" type="SlotBehavior"><slot name="a" delta="0.2"><move id="rleg3" angle="40"/>'
                    '</slot></behavior>')
    out = _run(tmp_path, "task=targeted_kick", "mode=evaluate", f"behaviour.file={kick}", "evaluate.trials=4",
               "evaluate.target_grid=[2,2]", "evaluate.workers=1", "sim=pybullet_fast", "task.timeout=1.0")
    assert out.returncode == 0, out.stderr
    evaluation = json.loads((tmp_path / "evaluation.json").read_text())
    assert evaluation["trials"] == 4 and evaluation["error_median"] > 3.0  # the targets are 3.75 m and more away
    assert "target error" in out.stdout + out.stderr


def test_only_a_users_mistake_is_one_line_anything_else_keeps_its_traceback():
    from nao_lab.cli import reported
    from nao_lab.errors import NaoLabError

    def mistake(cfg):
        raise NaoLabError("task.timeout=-1.0 must be > 0 s")

    def bug(cfg):
        raise ValueError("a bug of ours")

    with pytest.raises(SystemExit) as stop:
        reported(mistake, None)
    assert stop.value.code == 2
    with pytest.raises(ValueError, match="a bug of ours"):  # not swallowed as a user's mistake
        reported(bug, None)


def test_no_summary_trials_takes_the_best_candidate_and_writes_strict_json(tmp_path):
    out = _run(tmp_path, *TINY, "optimiser.summary_trials=0")
    assert out.returncode == 0, out.stderr
    text = (tmp_path / "summary.json").read_text()
    assert "Infinity" not in text and "NaN" not in text
    summary = json.loads(text)
    assert summary["result"] == "best" and summary["result_fitness_mean"] is None
    assert summary["trials"] == 0 and summary["total_generations"] == 2


def test_a_tampered_checkpoint_is_refused_in_one_line(tmp_path):
    out = _run(tmp_path, *TINY, "optimiser.max_generations=1")
    assert out.returncode == 0, out.stderr
    path = tmp_path / "checkpoint.pkl"
    path.write_bytes(path.read_bytes()[:-1] + b"!")
    again = _run(tmp_path / "again", f"resume={tmp_path}", "optimiser.max_generations=2")
    assert again.returncode == 2 and "Traceback" not in again.stderr + again.stdout
    assert "is truncated, changed, or signed by another user's key" in again.stderr + again.stdout


def test_a_grid_runs_in_parallel_and_is_summarised(tmp_path):
    """-m runs the grid through the joblib launcher with a core each (2 jobs at once on 2 cores),
    relative paths resolve from where nao-lab started, the grid's end tables it per setting, and
    mode=summarise writes the same table again."""
    sweep = tmp_path / "grid"
    out = subprocess.run([*NAO_LAB, "-m", "task=getup", "optimiser.max_generations=1", "optimiser.popsize=4",
                          "optimiser.summary_trials=2", "task.timeout=1.5", "task.still_time=0.3", "sim=pybullet_fast",
                          "behaviour.slots=2,3", "optimiser.seed=0,1", "hydra.launcher.n_jobs=2",
                          "behaviour.init_file=null", f"hydra.sweep.dir={sweep}"],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    logs = [(sweep / str(n) / "nao-lab.log").read_text() for n in range(4)]
    assert all("1 worker(s)" in text for text in logs)  # 2 cores shared by 2 jobs at once
    at_end = (sweep / "summary.md").read_text()  # the multirun's end callback wrote it
    (sweep / "summary.md").unlink()
    summary = _run(sweep / ".summarise", "mode=summarise", f"summarise.dir={sweep}")  # its own run dir is no job
    assert summary.returncode == 0, summary.stderr
    table = (sweep / "summary.md").read_text()
    assert table == at_end
    rows = [ln for ln in table.splitlines() if ln.startswith(("| 2 ", "| 3 "))]
    assert len(rows) == 2 and all("2/2" in r and " +- " in r for r in rows)  # two settings, two seeds each
    import csv as _csv

    with (sweep / "summary.csv").open() as fh:
        got = {r["behaviour.slots"]: r for r in _csv.DictReader(fh)}
    fitness = [json.loads((sweep / str(n) / "summary.json").read_text())["result_fitness_mean"] for n in range(4)]
    overrides = [(sweep / str(n) / ".hydra" / "overrides.yaml").read_text() for n in range(4)]
    two = [f for f, o in zip(fitness, overrides) if "behaviour.slots=2" in o]
    assert float(got["2"]["result fitness"]) == pytest.approx(sum(two) / 2)
    assert (sweep / "grid_fitness.png").stat().st_size > 1000


def test_a_grid_that_would_oversubscribe_the_cores_is_one_line(tmp_path):
    cores = os.cpu_count() or 1  # every core a job, two jobs at once: more than the machine, whatever it has
    out = subprocess.run([*NAO_LAB, "-m", "task=getup", "optimiser.max_generations=1", f"optimiser.workers={cores}",
                          "behaviour.slots=5,6", "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={tmp_path}"],
                         capture_output=True, text=True, cwd=ROOT, timeout=300)
    words = (f"optimiser.workers={cores} in each of 2 parallel jobs" if cores >= 2
             else "hydra.launcher.n_jobs=2 runs more jobs at once than the 1 cores")
    assert out.returncode != 0 and words in out.stderr + out.stdout
    assert "Traceback" not in out.stderr
    assert not list(tmp_path.rglob("generations.csv"))  # refused before any job searched


def test_summarise_refuses_a_directory_that_is_no_grid(tmp_path):
    out = _run(tmp_path / "s", "mode=summarise", f"summarise.dir={tmp_path / 'nothing'}")
    assert out.returncode == 2 and "no such directory" in out.stderr + out.stdout
    bad = tmp_path / "grid" / "0" / ".hydra"
    bad.mkdir(parents=True)
    (bad / "overrides.yaml").write_text("{{{: [")  # a malformed job record: one line, no traceback
    out = _run(tmp_path / "s2", "mode=summarise", f"summarise.dir={tmp_path / 'grid'}")
    assert out.returncode == 2 and "not a list of overrides" in out.stderr + out.stdout
    assert "Traceback" not in out.stderr


def test_a_runs_objective_is_its_results_fitness_over_fresh_trials(compose, tmp_path, monkeypatch):
    """What a sweeper optimises: the result's mean fitness over the summary's fresh trials."""
    from nao_lab.experiment import run_experiment

    monkeypatch.chdir(tmp_path)
    cfg = compose("task=getup", "optimiser.max_generations=1", "optimiser.popsize=4", "optimiser.summary_trials=3",
                  "optimiser.workers=1", "task.timeout=1.5", "task.still_time=0.3", "sim=pybullet_fast")
    got = run_experiment(cfg)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert got == pytest.approx(summary["result_fitness_mean"]) and summary["best_fitness"] != got


def test_relative_paths_resolve_from_where_nao_lab_started_in_a_grids_jobs(tmp_path):
    import shutil

    (tmp_path / "mine").mkdir()
    shutil.copyfile(ROOT / "experiments" / "getup" / "best_getup_a.xml", tmp_path / "mine" / "g.xml")
    out = subprocess.run([*NAO_LAB, "-m", "mode=evaluate", "behaviour.file=mine/g.xml", "evaluate.trials=2",
                          "sim=pybullet_fast", "evaluate.seed=1,2", f"hydra.sweep.dir={tmp_path / 'grid'}"],
                         capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    for n in (0, 1):
        assert json.loads((tmp_path / "grid" / str(n) / "evaluation.json").read_text())["trials"] == 2


def test_submitit_jobs_take_their_cpus_per_task(tmp_path):
    """hydra/launcher=submitit_local (the Slurm launcher's code, run here): each job's workers are
    the cores it was given."""
    out = subprocess.run([*NAO_LAB, "-m", "hydra/launcher=submitit_local", "hydra.launcher.cpus_per_task=1",
                          "task=getup", "optimiser.max_generations=1", "optimiser.popsize=4", "optimiser.summary_trials=2",
                          "task.timeout=1.5", "sim=pybullet_fast", "behaviour.slots=2,3", "behaviour.init_file=null",
                          f"hydra.sweep.dir={tmp_path}"],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    for n in (0, 1):
        assert "1 worker(s)" in (tmp_path / str(n) / "nao-lab.log").read_text()
