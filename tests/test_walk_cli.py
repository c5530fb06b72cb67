"""The walk and the walk-in kick from ``nao-lab``: a gait search, a PPO run and the walk-in kick's
search run end to end and their files play back as made; a walk's mistakes are one line."""

from __future__ import annotations

import json

import pytest

from nao_lab.behaviours import xml_io
from tests.conftest import cli_run

WALK = ["task=walk", "behaviour=gait", "sim=mujoco", "task.distance=1.0", "task.timeout=4.0", "optimiser.popsize=4",
        "optimiser.max_generations=2", "optimiser.summary_trials=3", "optimiser.workers=1"]


def test_a_gait_search_runs_end_to_end_and_its_file_plays_as_made(tmp_path):
    out = cli_run([f"hydra.run.dir={tmp_path}", *WALK, "behaviour.init_file=experiments/walk/hand_gait.xml",
                   "behaviour.search_radius=0.2", "optimiser=cma"])
    assert out.returncode == 0, out.stderr[-3000:]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert {"success_rate", "speed_mean", "fall_rate", "deviation_mean", "fouls_mean"} <= set(summary)
    gait = xml_io.load_gait(tmp_path / "result.xml")  # a gait file, recording how it was played
    assert gait.recorded["task.name"] == "walk" and gait.recorded["sim.engine"] == "mujoco"
    assert not (tmp_path / "result_fcp.xml").exists()  # FC Portugal's format has no gaits
    played = cli_run([f"hydra.run.dir={tmp_path / 'eval'}", "mode=evaluate", "task=walk", "behaviour=gait",
                      f"behaviour.file={tmp_path / 'result.xml'}", "sim=mujoco", "task.distance=1.0",
                      "task.timeout=4.0", "evaluate.trials=3", "evaluate.workers=1"])
    assert played.returncode == 0, played.stderr[-3000:]
    figures = json.loads((tmp_path / "eval" / "evaluation.json").read_text())
    assert figures["trials"] == 3 and figures["played_with"]["task.name"] == "walk"


def test_a_walk_policy_trains_from_nao_lab(tmp_path):
    out = cli_run([f"hydra.run.dir={tmp_path}", "task=walk", "optimiser=ppo", "sim=mujoco", "reward=walk_progress",
                   "task.timeout=1.0", "optimiser.frames_per_batch=128", "optimiser.envs_per_worker=2",
                   "optimiser.epochs=2", "optimiser.eval_every=1", "optimiser.eval_episodes=1",
                   "optimiser.total_frames=256", "optimiser.summary_trials=2", "optimiser.logger=none",
                   "evaluate.workers=1"])
    assert out.returncode == 0, out.stderr[-3000:]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["trials"] == 2 and "speed_all_mean" in summary and (tmp_path / "policy.pt").exists()


def test_the_walk_in_kick_searches_its_switch_and_records_it(tmp_path):
    out = cli_run([f"hydra.run.dir={tmp_path}", "experiment=kick_walk_mujoco", "task.approach_gait=experiments/walk/hand_gait.xml",
                   "task.approach_distance=[1.0,1.0]", "task.timeout=2.0", "optimiser.popsize=4", "optimiser.trials=1",
                   "optimiser.max_generations=1", "optimiser.summary_trials=2", "optimiser.workers=1",
                   "optimiser.max_wall_time=120"])
    assert out.returncode == 0, out.stderr[-3000:]
    result = xml_io.recorded(tmp_path / "result.xml")
    assert result["task.approach"] == "walk" and result["task.approach_gait"] == "experiments/walk/hand_gait.xml"
    for key in ("task.switch_distance", "task.switch_phase", "task.switch_slow", "task.switch_pace"):
        assert key in result
    assert 0.0 <= float(result["task.switch_distance"]) <= 0.3 and 0.0 <= float(result["task.switch_slow"]) <= 1.2


@pytest.mark.parametrize("args, words", [
    (["task=walk"], "task=walk plays behaviour=gait or behaviour=neural, not behaviour=slots"),
    (["task=getup", "behaviour=gait"], "task=getup plays behaviour=slots or behaviour=neural, not behaviour=gait"),
    (["task=walk", "behaviour=gait", "mode=evaluate", "behaviour.file=experiments/kick/best_kick.xml"],
     "slots, not a gait: play it with behaviour=slots"),
    (["task=walk", "behaviour=gait", "behaviour.searched=[stride]"], "'stride' is not a gait parameter"),
    (["task=walk", "behaviour=gait", "task.distance=0"], "task.distance=0.0 must be"),
    (["task=walk", "behaviour=gait", "robot=t1"], "behaviour=gait walks the NAO types"),
    (["task=walk", "behaviour=gait", "robot=t1", "mode=evaluate", "behaviour.file=experiments/walk/best_gait.xml",
      "sim=league_mujoco"], "was made for robot.type_id=0 (this run has robot.model=T1): add robot=nao0"),
    (["task=kick", "task.approach=walk", "task.approach_gait=nowhere.xml"], "task.approach_gait=nowhere.xml: no such file"),
    (["task=kick", "task.approach=walk", "optimiser=ppo", "reward=kick_sparse"], "is a slot kick's"),
    (["task=kick", "+behaviour.switch.distance=[0,0.3]"], "needs task=kick task.approach=walk"),
])
def test_a_walks_mistakes_are_one_line(tmp_path, args, words):
    out = cli_run([f"hydra.run.dir={tmp_path}", *args], timeout=120)  # refused before anything runs
    assert out.returncode == 2, out.stderr[-2000:]
    text = out.stderr + out.stdout
    errors = [ln for ln in text.splitlines() if "[ERROR]" in ln or ln.startswith("error:")]
    assert len(errors) == 1 and words in errors[0], text
    assert "Traceback" not in text
