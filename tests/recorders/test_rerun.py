"""Rerun recordings, read back with the SDK: the entities and the number of frames expected."""

from __future__ import annotations

import json
import warnings
from collections import Counter

import pytest

from tests.conftest import ROOT
from tests.test_cli import TINY, _run


def _rows(path):
    """Rows per entity on the timelines (static rows apart), and the static entities."""
    import rerun as rr

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # an unfinished file's missing footer is not our concern here
        chunks = rr.chunk.RrdReader(path).stream().to_chunks()
    rows, static = Counter(), set()
    for ch in chunks:
        if ch.is_static:
            static.add(ch.entity_path)
        else:
            rows[ch.entity_path] += ch.num_rows
    return rows, static


def test_a_replayed_kick_is_recorded_cycle_by_cycle(tmp_path):
    out = _run(tmp_path, "mode=replay", "task=kick", "behaviour.file=experiments/kick/best_kick_pybullet.xml", "sim=pybullet_fast")
    assert out.returncode == 0, out.stderr
    replay = json.loads((tmp_path / "replay.json").read_text())
    (outcome,) = replay["outcomes"]
    rows, static = _rows(tmp_path / "recording.rrd")
    frames = 1 + round(0.5 / 0.02) + outcome["cycles"]  # the reset, the settle, the episode (roll-out included)
    from nao_lab.robot import build_robot

    for b in build_robot(0).bodies:
        assert rows[f"/episodes/replay_0/robot/{b.name}"] == frames, b.name
        assert f"/episodes/replay_0/robot/{b.name}" in static  # its shape, drawn once
    assert rows["/episodes/replay_0/series/head_height"] == frames
    assert rows["/episodes/replay_0/series/rollout"] == frames
    assert 0 < rows["/episodes/replay_0/ball"] < frames  # not at the reset: the ball is placed after it
    assert rows["/episodes/replay_0/series/joints/rlj3/target"] == frames
    assert rows["/episodes/replay_0/outcome"] == 1 and "/ground" in static


def test_an_optimisation_records_its_generations_best_and_its_result(tmp_path):
    out = _run(tmp_path, "task=getup", *TINY, "recorder=rerun", "recorder.every=2", "recorder.joints=false")
    assert out.returncode == 0, out.stderr
    rows, _ = _rows(tmp_path / "recording.rrd")
    assert rows["/run/fitness/best"] == 2 and rows["/run/success_rate"] == 2  # two generations
    episodes = {p.split("/")[2] for p in rows if p.startswith("/episodes/")}
    assert episodes == {"gen_0001", "gen_0002", "result"}  # the first, every 2nd, the result
    assert not any("/joints/" in p for p in rows)
    assert rows["/episodes/result/robot/torso"] == rows["/episodes/result/series/head_height"] > 10
    # a resume records beside the first part, never over it
    first = (tmp_path / "recording.rrd").read_bytes()
    more = _run(tmp_path / "again", *[a for a in TINY if "max_generations" not in a], "optimiser.max_generations=3",
                f"resume={tmp_path}")
    assert more.returncode == 0, more.stderr
    assert (tmp_path / "recording.rrd").read_bytes() == first
    rows2, _ = _rows(tmp_path / "recording_2.rrd")
    assert rows2["/run/fitness/best"] == 1  # generation 3 only
    stop = _run(tmp_path / "again2", *[a for a in TINY if "max_generations" not in a], "optimiser.max_generations=4",
                "recorder=none", f"resume={tmp_path}")  # watching is the command line's to change
    assert stop.returncode == 0, stop.stderr
    assert not (tmp_path / "recording_3.rrd").exists()


def test_a_viewer_that_cannot_be_reached_is_one_line(tmp_path):
    out = _run(tmp_path, "mode=replay", "behaviour.file=experiments/getup/best_getup_a.xml", "sim=pybullet_fast",
               "recorder=rerun", "recorder.mode=connect", "recorder.url=not-a-url")
    assert out.returncode == 2 and "recorder.mode=connect" in out.stderr + out.stdout
    assert "Traceback" not in out.stderr
