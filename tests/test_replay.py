"""Artefacts replay as they were made: behaviour files record how they are played, a resumed run
runs its own config, a run directory re-runs bit-identically."""

from __future__ import annotations

import csv
import json
import logging
import sys
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.config import typed
from nao_lab.errors import NaoLabError
from nao_lab.replay import apply_recorded, recorded_settings, restore_run_config
from tests.conftest import ROOT, cli_run

NAO_LAB = [sys.executable, "-m", "nao_lab.cli"]
TINY = ["optimiser.max_generations=2", "optimiser.popsize=4", "optimiser.summary_trials=2", "optimiser.workers=1",
        "task.timeout=1.5", "task.still_time=0.3", "sim=pybullet_fast", "optimiser.max_wall_time=0"]


def _run(run_dir: Path, *args: str, cwd: Path = ROOT):
    return cli_run([f"hydra.run.dir={run_dir}", *args], cwd=cwd)


def _rows(path: Path) -> list[dict]:
    with path.open() as fh:
        return [{k: v for k, v in r.items() if k != "wall_time"} for r in csv.DictReader(fh)]


# -- behaviour files ------------------------------------------------------------------------
def test_a_written_file_records_how_it_is_played_in_both_formats(compose):
    cfg = typed(compose("task=kick", "behaviour.profile=linear", "task.after_move=harmonised"))
    rec = recorded_settings(cfg)
    assert rec["task.name"] == "kick" and rec["task.after_move"] == "harmonised" and rec["task.stance"] == "bent_knees"
    assert rec["task.ball_offset"] == "[0.168, -0.053]" and rec["robot.type_id"] == "0"
    assert rec["sim.engine"] == "pybullet"
    b = SlotBehaviour((Slot(0.2, {"rlj3": 10.0}),), profile="linear", recorded=rec)
    for fmt in ("dissertation", "fcp"):
        text = xml_io.dumps(b, fmt=fmt)
        back = xml_io.loads(text)
        assert back.profile == "linear" and back.recorded == {**rec, "behaviour.profile": "linear"}
        root = ET.fromstring(text)  # FC Portugal's reader (ElementTree) passes over the attributes
        assert root.attrib["behaviour.profile"] == "linear" and len(root) == 1
    # FC Portugal's own files record nothing: the config decides
    assert xml_io.loads('<behavior description="k" auto_head="1"><slot delta="0.1"/></behavior>').recorded == {}


def test_the_file_decides_unless_the_command_line_does(compose, caplog):
    cfg = typed(compose("task=kick"))
    rec = {"behaviour.profile": "linear", "task.after_move": "harmonised", "task.name": "kick", "robot.type_id": "0"}
    played = apply_recorded(cfg, rec, "k.xml", ["task=kick"])
    assert played.behaviour.profile == "linear" and played.task.after_move == "harmonised"
    assert cfg.behaviour.profile == "sinusoidal"  # the given config is left as it was
    with caplog.at_level(logging.WARNING, logger="nao_lab"):
        mine = apply_recorded(cfg, rec, "k.xml", ["task=kick", "behaviour.profile=sinusoidal"])
    assert mine.behaviour.profile == "sinusoidal" and mine.task.after_move == "harmonised"
    assert "k.xml was made with behaviour.profile=linear; played with sinusoidal" in caplog.text


def test_a_file_made_for_another_task_or_robot_says_how_to_play_it(compose):
    getup = typed(compose())
    with pytest.raises(NaoLabError, match=r"k.xml was made for task.name=kick .* add task=kick"):
        apply_recorded(getup, {"task.name": "kick"}, "k.xml", [])
    with pytest.raises(NaoLabError, match=r"made for robot.type_id=2 .* add robot=nao2"):
        apply_recorded(getup, {"robot.type_id": "2"}, "g.xml", [])
    kicked = apply_recorded(typed(compose("task=targeted_kick")), {"task.name": "kick"}, "k.xml", ["task=targeted_kick"])
    assert kicked.task.name == "targeted_kick"  # asked for on the command line: played so, with a warning
    with pytest.raises(NaoLabError, match=r"made for sim.engine=mujoco .* add sim=mujoco"):
        apply_recorded(getup, {"sim.engine": "mujoco"}, "m.xml", [])
    assert apply_recorded(typed(compose("sim=mujoco")), {"sim.engine": "mujoco"}, "m.xml", ["sim=mujoco"]).sim.engine == "mujoco"
    on_pybullet = apply_recorded(getup, {"sim.engine": "mujoco"}, "m.xml", ["sim=pybullet"])  # a transfer, asked for
    assert on_pybullet.sim.engine == "pybullet"


MUJOCO_MADE = ("best_kick.xml", "best_kick_fcp.xml",  # the committed kick (kick_mujoco_linear's) and its export
               "best_gait.xml", "hand_gait.xml")  # the committed walk (walk_mujoco's) and the hand gait it began from


def test_the_committed_files_record_how_their_figures_were_made():
    kick = xml_io.recorded(ROOT / "experiments" / "kick" / "best_kick_pybullet.xml")
    assert kick["behaviour.profile"] == "linear" and kick["task.name"] == "kick" and kick["task.after_move"] == "direct"
    getup = xml_io.recorded(ROOT / "experiments" / "getup" / "best_getup_a.xml")
    assert getup["task.after_move"] == "harmonised" and getup["task.fall"] == "back"
    assert getup["behaviour.profile"] == "sinusoidal"
    for path in (ROOT / "experiments").rglob("*.xml"):  # every file nao-lab wrote there
        if path.name == "init.xml":  # a run's copy of the file it started from, made wherever that was
            continue
        rec = xml_io.recorded(path)
        made_on = ("league" if "league" in path.parts else  # the league's 2026 robots' (experiments/league)
                   "simspark" if "simspark" in str(path) else  # searched on the NAO's league server itself
                   "ensemble" if "ensemble" in str(path) else  # searched on MuJoCo and pybullet at once
                   "mujoco" if "mujoco" in str(path) or path.name in MUJOCO_MADE else "pybullet")
        gait = "<gait " in xml_io.read(path)  # a gait has no profile: its file is its parameters
        assert (gait and rec["task.name"] == "walk") or "behaviour.profile" in rec, path
        assert rec["sim.engine"] == made_on, path


def test_evaluate_plays_a_kick_as_its_file_says(tmp_path):
    """best_kick_pybullet.xml was searched with the linear profile: played without saying so, it is
    played linear (the README's command; before, it played sinusoidal and fell in 74%)."""
    out = _run(tmp_path, "mode=evaluate", "task=kick", "behaviour.file=experiments/kick/best_kick_pybullet.xml",
               "evaluate.trials=2", "evaluate.workers=1")
    assert out.returncode == 0, out.stderr
    result = json.loads((tmp_path / "evaluation.json").read_text())
    assert result["played_with"]["behaviour.profile"] == "linear"
    assert result["distance_mean"] > 1.5  # played sinusoidal it stays near 0.7 m
    wrong = _run(tmp_path / "as_getup", "mode=evaluate", "behaviour.file=experiments/kick/best_kick_pybullet.xml")
    assert wrong.returncode == 2 and "was made for task.name=kick" in wrong.stdout + wrong.stderr


# -- resumed runs ---------------------------------------------------------------------------
def test_resume_restores_the_runs_config_and_refuses_another(compose):
    run = typed(compose("task=kick", "optimiser.popsize=6", "behaviour.slots=2", "optimiser.max_generations=3"))
    stored = OmegaConf.to_yaml(run)
    now = typed(compose("resume=/r", "optimiser.max_generations=9"))  # a getup default, the budget raised
    restored = restore_run_config(now, stored, "/r", ["resume=/r", "optimiser.max_generations=9"])
    assert restored.task.name == "kick" and restored.optimiser.popsize == 6 and restored.behaviour.slots == 2
    assert restored.optimiser.max_generations == 9 and restored.resume == "/r"
    kept = restore_run_config(now, stored, "/r", ["resume=/r"])
    assert kept.optimiser.max_generations == 3  # not on the command line: the run's own budget
    with pytest.raises(NaoLabError, match=r"resume=/r: optimiser.popsize=8 differs from the run's 6"):
        restore_run_config(typed(compose("optimiser.popsize=8")), stored, "/r", ["resume=/r", "optimiser.popsize=8"])
    with pytest.raises(NaoLabError, match=r"resume=/r: task.* differs from the run's"):
        restore_run_config(typed(compose("task=targeted_kick")), stored, "/r", ["resume=/r", "task=targeted_kick"])


def test_a_resumed_run_needs_no_overrides_logs_into_its_run_and_a_finished_one_runs_nothing(tmp_path):
    run = tmp_path / "run"
    first = _run(run, *TINY, "optimiser.checkpoint_every=1", "optimiser.max_generations=1")
    assert first.returncode == 0, first.stderr
    # go on without repeating the run's overrides: its popsize 4 and 1.5 s timeout, not the defaults
    more = _run(tmp_path / "elsewhere", f"resume={run}", "optimiser.max_generations=2")
    assert more.returncode == 0, more.stderr
    rows = _rows(run / "generations.csv")
    # popsize 4 x 2 noisy trials a generation (the default popsize 16 would make it 64)
    assert [r["generation"] for r in rows] == ["1", "2"] and rows[1]["evaluations"] == "16"
    log = (run / "nao-lab.log").read_text()
    assert "resume: optimiser.popsize=4 as the run has it" in log and log.count("optimising getup") == 2
    assert not (tmp_path / "elsewhere").exists()  # the resumed run's log went into its own directory
    assert (run / ".hydra" / "config.yaml").read_text().count("popsize: 4") == 1  # the run's config kept
    # finished, and nothing in the budget to go on with: says so, runs nothing
    again = _run(run, f"resume={run}")
    assert again.returncode == 0, again.stderr
    assert "the run finished (max_generations=2) after generation 2; nothing to run" in again.stdout + again.stderr
    assert len(_rows(run / "generations.csv")) == 2
    refused = _run(run, f"resume={run}", "task=kick")
    assert refused.returncode == 2 and "differs from the run's" in refused.stdout + refused.stderr


def test_a_run_directory_re_runs_bit_identically(tmp_path):
    """Its .hydra/config.yaml and its files are the whole recipe: the same rows and the same XML."""
    first = _run(tmp_path / "a", *TINY)
    assert first.returncode == 0, first.stderr
    again = cli_run([f"--config-path={tmp_path / 'a' / '.hydra'}", "--config-name=config",
                     f"hydra.run.dir={tmp_path / 'b'}"])
    assert again.returncode == 0, again.stderr
    assert _rows(tmp_path / "a" / "generations.csv") == _rows(tmp_path / "b" / "generations.csv")
    for name in ("best.xml", "result.xml", "favourite_fcp.xml"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text(), name
    a, b = (json.loads((tmp_path / d / "summary.json").read_text()) for d in "ab")
    assert {k: v for k, v in a.items() if k != "wall_time"} == {k: v for k, v in b.items() if k != "wall_time"}


def test_a_run_keeps_the_init_file_it_started_from(tmp_path):
    init = tmp_path / "init_source.xml"
    xml_io.save(replace(SlotBehaviour((Slot(0.3, {"llj3": 10.0}),)), profile="sinusoidal"), init)
    run = tmp_path / "run"
    out = _run(run, *TINY, "optimiser.max_generations=1", f"behaviour.init_file={init}", "behaviour.slots=1",
               "behaviour.search_radius=10")
    assert out.returncode == 0, out.stderr
    assert (run / "init.xml").read_text() == init.read_text()
    init.write_text("not xml any more")  # changed since: the resume reads the run's own copy
    more = _run(run, f"resume={run}", "optimiser.max_generations=2")
    assert more.returncode == 0, more.stderr
    assert len(_rows(run / "generations.csv")) == 2


def test_a_mujoco_kick_records_its_ball_contact_and_another_engine_ignores_it(compose):
    cfg = typed(compose("task=kick", "sim=mujoco", "sim.ball_robot_bounce=0.5"))
    rec = recorded_settings(cfg)
    assert rec["sim.ball_robot_bounce"] == "0.5" and rec["sim.ball_robot_cfm"] == "0.00459"  # conf/sim/mujoco.yaml's
    mujoco = typed(compose("task=kick", "sim=mujoco"))
    assert apply_recorded(mujoco, rec, "m.xml", ["sim=mujoco"]).sim.ball_robot_bounce == 0.5  # played as made
    mine = typed(compose("task=kick", "sim=mujoco", "sim.ball_robot_bounce=0.7"))
    assert apply_recorded(mine, rec, "m.xml", ["sim=mujoco", "sim.ball_robot_bounce=0.7"]).sim.ball_robot_bounce == 0.7
    on_pybullet = apply_recorded(typed(compose("task=kick")), rec, "m.xml", ["task=kick", "sim=pybullet"])
    assert on_pybullet.sim.engine == "pybullet" and on_pybullet.sim.ball_robot_bounce == 0.0  # pybullet's own, not MuJoCo's


def test_artefacts_older_than_the_contact_fit_replay_with_the_servers_mix(compose):
    """MuJoCo files and runs made before the ball-robot settings existed were made with the
    server's mix (MujocoSettings.BEFORE), not with today's fit."""
    from nao_lab.replay import made_before
    from nao_lab.sim.mujoco_backend import MujocoSettings

    mujoco = typed(compose("task=kick", "sim=mujoco"))
    assert mujoco.sim.ball_robot_bounce == pytest.approx(0.846)  # today's fit
    old = apply_recorded(mujoco, {"sim.engine": "mujoco", "task.name": "kick"}, "old.xml", ["sim=mujoco"])
    assert {k: old.sim[k] for k in MujocoSettings.BEFORE} == MujocoSettings.BEFORE
    stored = made_before({"engine": "mujoco", "cycle": 0.02})
    assert stored["ball_robot_cfm"] == 0.02505 and made_before({"engine": "pybullet"}) == {"engine": "pybullet"}


def test_the_robot_ground_contact_is_recorded_and_the_command_line_still_sets_it(compose):
    """``sim.ground_robot_*``: composed from the command line, written into a file made with them,
    played as made; a file older than them gets the server's mix, unless the command line says."""
    cfg = typed(compose("task=kick", "sim=mujoco", "sim.ground_robot_slip=0.01"))
    rec = recorded_settings(cfg)
    assert rec["sim.ground_robot_slip"] == "0.01" and rec["sim.ground_robot_erp"] == "0.4"
    assert apply_recorded(typed(compose("task=kick", "sim=mujoco")), rec, "m.xml", ["sim=mujoco"]).sim.ground_robot_slip == 0.01
    older = {"sim.engine": "mujoco", "task.name": "kick"}
    assert apply_recorded(typed(compose("task=kick", "sim=mujoco")), older, "o.xml", ["sim=mujoco"]).sim.ground_robot_slip == 5e-3
    mine = apply_recorded(cfg, older, "o.xml", ["sim=mujoco", "sim.ground_robot_slip=0.01"])
    assert mine.sim.ground_robot_slip == 0.01
