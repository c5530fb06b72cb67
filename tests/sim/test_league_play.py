"""A league 2026 robot played in its world: the stances stand, lying is lying, and mode=check
robot=t1|k1 says so (the lean world; the server's physics to the last digit)."""

from __future__ import annotations

import pytest

from nao_lab.robot import league_robots
from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim import league_play
from nao_lab.sim.league_link import LeanLink
from tests.conftest import cli_run, needs_league_server

pytestmark = needs_league_server


@pytest.mark.parametrize("robot", ["T1", "K1"])
def test_both_stances_stand_and_the_fall_height_parts_standing_from_lying(robot):
    spec = read_league_robot(robot)
    facts = league_play.measure(spec)
    assert facts.stands_zero and facts.stands_ready
    assert facts.ready_height < facts.standing_height < spec.torso_height + 0.001  # bent knees are lower
    assert max(facts.lying_back_height, facts.lying_front_height) < facts.fall_height < facts.ready_height
    assert facts.fall_height == pytest.approx((max(facts.lying_back_height, facts.lying_front_height)
                                               + facts.ready_height) / 2)


def test_the_ready_stance_bends_the_knees_and_lying_on_the_back_faces_up():
    spec = read_league_robot("T1")
    with LeanLink("T1") as link:
        ready = league_play.stance(spec, link.layout, "ready")
        knee = link.layout.joints.index("q_rlj4")
        assert ready[0, knee] == 2 * league_robots.READY_BEND and ready[2, knee] == league_play.STAND_GAINS["legs"][0]
        # the arms lowered: the left shoulder's roll negative, the right's positive (the zero pose holds them out)
        left, right = (ready[0, link.layout.joints.index(f"q_{side}aj2")] for side in "lr")
        assert left == -league_robots.READY_ARMS and right == league_robots.READY_ARMS
        league_play.hold(link, league_play.placement(spec, "back"), league_play.stance(spec, link.layout, "limp"), 2.0)
        w, x, y, z = link.perceive()[link.layout.slices["quat"]]
    # the torso's x axis (its chest) in the world: up when it lies on its back
    chest_up = 2 * (x * z - w * y)
    assert chest_up > 0.9


def test_a_bad_stance_or_side_is_refused():
    spec = read_league_robot("T1")
    with pytest.raises(ValueError, match="zero, ready or limp"):
        league_play.stance(spec, None, "crouch")
    with pytest.raises(ValueError, match="back or front"):
        league_play.placement(spec, "side")


@pytest.mark.parametrize("robot, height", [("t1", 0.64), ("k1", 0.52)])
def test_mode_check_summarises_a_league_robot_and_plays_it(tmp_path, robot, height):
    out = cli_run([f"hydra.run.dir={tmp_path}", f"robot={robot}", "mode=check", "check.cycles=100"])
    assert out.returncode == 0, out.stderr[-2000:]
    text = out.stdout + out.stderr
    assert "hinges" in text and "stands at" in text and "fallen below" in text
    final = float(text.split("torso height ")[1].split()[0])
    assert final > height  # the ready stance held


def test_mode_check_records_the_t1_with_its_meshes_for_rerun(tmp_path):
    """recorder=rerun: every visual mesh of the MJCF logged once in its body, every body moved
    every cycle of the passive episode, the torso's height and each joint as series."""
    from tests.recorders.test_rerun import _rows

    out = cli_run([f"hydra.run.dir={tmp_path}", "robot=t1", "mode=check", "check.cycles=50", "recorder=rerun"])
    assert out.returncode == 0, out.stderr[-2000:]
    rows, static = _rows(tmp_path / "recording.rrd")
    spec = read_league_robot("T1")
    meshes = {p for p in static if "/mesh" in p}
    assert len(meshes) == len(spec.visuals) == 24
    assert all(p.startswith(f"/check/T1/{v.body}/mesh") for p, v in zip(sorted(meshes, key=lambda p: int(p.rsplit("mesh", 1)[1])),
                                                                      spec.visuals))
    cycles = 50 - 2  # from the cycle the placement shows
    for body in spec.bodies:
        assert rows[f"/check/T1/{body}"] == cycles, body
    assert rows["/check/series/torso_height"] == cycles and rows["/check/series/joints/rlj4"] == cycles
