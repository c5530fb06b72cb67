"""The command line: every config option composes, errors are one line, the modes run."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from hydra.utils import instantiate

from tests.conftest import ROOT

NAO_LAB = [sys.executable, "-m", "nao_lab.cli"]
GROUPS = {g: sorted(p.stem for p in (ROOT / "conf" / g).glob("*.yaml")) for g in ("robot", "sim", "server", "referee")}


def _run(tmp_path: Path, *args: str):
    return subprocess.run([*NAO_LAB, f"hydra.run.dir={tmp_path}", *args], capture_output=True, text=True, cwd=ROOT)


@pytest.mark.parametrize("group, option", [(g, o) for g, opts in GROUPS.items() for o in opts])
def test_every_group_option_composes_and_instantiates(compose, group, option):
    cfg = compose(f"{group}={option}")
    obj = instantiate(cfg[group], _convert_="all")
    assert obj is not None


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


def test_run_mode_writes_its_summary(tmp_path):
    out = _run(tmp_path, "mode=run", "demo.seconds=0.4", "robot=nao2")
    assert out.returncode == 0, out.stderr
    summary = json.loads((tmp_path / "demo.json").read_text())
    assert summary["robot_type"] == 2 and summary["cycles"] == 20 and not summary["sim_failed"]


def test_help_lists_the_groups(tmp_path):
    out = _run(tmp_path, "--help")
    assert out.returncode == 0
    for group in GROUPS:
        assert f"{group}:" in out.stdout


@pytest.mark.parametrize("args, words", [
    (["robot=nao7"], "Could not find 'robot/nao7'"),
    (["mode=dance"], "mode='dance' is not a mode"),
    (["referee.mode=gentle"], "referee.mode='gentle'"),
    (["sim.time_step=0.003"], "must divide the control cycle"),
    (["sim.bogus=1"], "Key 'bogus' not in"),
])
def test_user_mistakes_get_a_clear_error_and_no_traceback(tmp_path, args, words):
    out = _run(tmp_path, *args)
    assert out.returncode != 0
    assert words in out.stderr + out.stdout
    assert "Traceback" not in out.stderr + out.stdout
