"""The kick's one definition on a league 2026 robot: the T1's ball placed by the monitor at its
foot, the foot's touch, the ball's roll and the outcome, on the lean world's truth."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.optimisers.evaluator import EvalJob, SerialEvaluator, WorldSpec
from nao_lab.robot import robot_of
from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim.league_link import Layout, LeanLink
from nao_lab.sim.league_settings import LeagueWorldSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks import make_env
from nao_lab.tasks.kick import KickScene, KickSettings
from tests.conftest import needs_league_server

pytestmark = needs_league_server

T1 = robot_of("T1")
# conf/robot_task/t1_kick.yaml's
KICK = replace(KickSettings(), robot_position=(-3.0, 0.0), field_size=(55.0, 36.0), ball_offset=(0.24, 0.0),
               fall_height=0.39, rollout_distance=0.0)
READY = dict(zip(T1.joint_names, T1.pose_deg("bent_knees")))
SHIFT = {"llj2": -5.0, "rlj2": -5.0, "llj6": 5.0, "rlj6": 5.0}  # the weight onto the left foot
# experiments/league/t1_kick_init.py's kick: shifted, the right leg drawn back, swung, straightened into the ball
SWING = SlotBehaviour(tuple(Slot(d, dict(READY, **SHIFT, **c)) for d, c in (
    (0.5, {}), (0.3, {"rlj1": 15.0, "rlj4": 70.0, "rlj5": -20.0}), (0.2, {"rlj1": -60.0, "rlj4": 80.0, "rlj5": -20.0}),
    (0.15, {"rlj1": -50.0, "rlj4": 10.0, "rlj5": 0.0}))))


def _outcomes(task: KickSettings, jobs, server: ServerSettings | None = None, world: str = "lean"):
    sim = replace(LeagueWorldSettings(), world=world)
    ev = SerialEvaluator(WorldSpec("T1", sim, RefereeSettings(), server or ServerSettings(), task))
    try:
        return ev.evaluate(jobs)
    finally:
        ev.close()


def test_the_feet_are_the_mjcfs_foot_markers_and_their_boxes():
    t1, k1 = read_league_robot("T1"), read_league_robot("K1")
    assert t1.feet == k1.feet == ("lfoot", "rfoot")
    # T1/robot.xml: <geom class="collision" name="right_foot" type="box" size="0.1115 0.05 0.015" pos="0.01 0 -0.015"/>
    assert t1.foot_boxes["rfoot"].body == "right_foot_link"
    assert t1.foot_boxes["rfoot"].pos == (0.01, 0.0, -0.015) and t1.foot_boxes["rfoot"].half == (0.1115, 0.05, 0.015)
    # K1/robot.xml: <geom class="collision" type="box" pos="0.026 0 -0.02" size="0.09 0.035 0.018" .../>
    assert k1.foot_boxes["lfoot"].body == "left_foot_link" and k1.foot_boxes["lfoot"].half == (0.09, 0.035, 0.018)


def test_the_lean_worlds_layout_is_the_one_nao_lab_reads_it_by():
    with LeanLink("T1") as link:
        assert link.layout == Layout.of(T1)
        assert link.layout.ball_radius == pytest.approx(0.11)  # rcsssmj's soccer ball
        assert T1.ball_radius == link.layout.ball_radius  # read from the MJCF, no world started, the compiled one's


def test_the_ball_lies_still_ahead_of_the_kicking_foot():
    env = make_env(KICK, robot=T1, sim=LeagueWorldSettings(), action_mode="targets_all", truncate=False)
    try:
        env.reset(seed=3)
        p = env.sim.last
        foot = p.box_pos[env.sim.box_names.index("rfoot")]
        scene = env.task.scene
        # the right foot's box centre: the foot body, then the box's offset (0.01, 0, -0.015) in it
        # its sole on the ground: sunk 8 mm into it (the MJCF's soft foot contact, solimp 0.015; MuJoCo's
        # geom_xpos of right_foot reads the same 0.00698 m in the league's interpreter)
        assert 0.0 < foot[2] < 0.015
        ahead = KickScene(foot[:2], scene.yaw, scene.ball_start, None).relative(p.ball_pos[:2])
        assert ahead == pytest.approx([0.24, 0.0], abs=0.002)
        assert p.ball_pos[2] == pytest.approx(0.11, abs=0.002) and np.linalg.norm(p.ball_vel) < 0.01
        assert env.sim.ball_contacts() == ()
    finally:
        env.close()


def test_a_swing_of_the_right_leg_kicks_the_ball_forward_with_the_right_foot():
    out, = _outcomes(KICK, [EvalJob(SWING, 1)])
    assert not out.sim_failed and out.touched_by == "rfoot"
    assert out.touch_slot == 4  # met as the knee straightens, the fourth slot
    assert 5.0 < out.dx and abs(out.dy) < out.dx  # forward, far (9.7 m: a 0.11 m ball weighs little to a 31.6 kg robot)
    assert out.fell  # and the robot falls after it (what the search is for)
    assert math.isfinite(out.fitness)


def test_a_league_robots_kick_is_never_rolled_out():
    """The NAO's ball far from the robot rolls on in a world of its own; a league robot shares the
    ball's world and may fall while it rolls (a T1 kick of 28 m fell 2 s after it in every server
    trial while the roll-out, not watching it, said it stood), so every cycle is stepped and
    watched, and a roll-out is refused in one line."""
    from nao_lab.tasks.kick import check

    with pytest.raises(ValueError, match="task.rollout_distance=1.0: a league robot shares the ball's world"):
        check(replace(KICK, rollout_distance=1.0), None, T1)
    assert not hasattr(robot_of("T1"), "roll_ball")


def test_a_ball_inside_a_league_robots_foot_is_refused_before_any_world_starts():
    """The ball (0.11 m round, on the ground) has its centre 0.08 m above the top of the foot box
    (0.03 m high, its toe edge 0.1115 m ahead of its centre), so it clears the toe only beyond
    0.1115 + sqrt(0.11^2 - 0.08^2) = 0.187 m: 0.18 m is refused in one line by the stance's own
    kinematics, before any world starts; 0.2 m and 0.24 m (the conf's) are clear."""
    from nao_lab.tasks.kick import check

    with pytest.raises(ValueError, match=r"task.ball_offset=\[0.18, 0.0\] puts the ball inside the robot's rfoot"):
        check(replace(KICK, ball_offset=(0.18, 0.0)), None, T1)
    with pytest.raises(ValueError, match=r"puts the ball inside the robot's lfoot"):  # beside the other foot
        check(replace(KICK, ball_offset=(0.0, 0.2)), None, T1)
    check(KICK, None, T1)
    check(replace(KICK, ball_offset=(0.2, 0.0)), None, T1)
    with pytest.raises(ValueError, match=r"the ball at field \(27.7"):  # past the 55 m field's end
        check(replace(KICK, robot_position=(27.5, 0.0)), None, T1)


def test_the_feet_by_the_mjcfs_chain_are_where_the_lean_world_has_them():
    """The server's text has no feet: there a foot's box is the torso's pose and the joints'
    angles through the MJCF's chain, which must be where the lean world's MuJoCo puts it."""
    env = make_env(KICK, robot=T1, sim=LeagueWorldSettings(), action_mode="targets_all", truncate=False)
    try:
        env.reset(seed=3)
        for k in range(30):  # the right leg drawn back: not the stance's pose
            env.drive(_targets(k))
        p = env.sim.last
        rot = p.torso_rot
        for i, foot in enumerate(env.sim.box_names):
            pos, frame = T1.foot_box_pose(foot, p.q)
            assert p.torso_pos + rot @ pos == pytest.approx(p.box_pos[i], abs=0.004)  # the torso's pose is read to 1 mm
            assert rot @ frame == pytest.approx(p.box_rot[i], abs=0.01)
    finally:
        env.close()


def _targets(k: int) -> np.ndarray:
    q = dict(READY, **SHIFT, rlj1=15.0 * min(1, k / 20), rlj4=30.0 + 40.0 * min(1, k / 20))
    return np.array([q[n] for n in T1.joint_names])


def test_the_server_judges_a_kick_by_what_its_vision_sees(tmp_path):
    """On rcssservermj (sim=league) the ball is the agent's vision of it, the feet come from the
    kinematics and no contact is reported: a ball placed in view, 1.5 m ahead, left alone, is
    seen at rest where the monitor put it; a ball kicked by a robot that falls is lost from view
    and gets no distance (not the last place it was seen)."""
    from nao_lab.tasks.kick import describe, summarise

    standing = SlotBehaviour((Slot(0.2, dict(READY)),))
    server = ServerSettings()
    ahead = replace(KICK, ball_offset=(1.5, 0.0), timeout=3.0)
    ev = SerialEvaluator(WorldSpec("T1", replace(LeagueWorldSettings(), world="server"), RefereeSettings(), server, ahead))
    try:
        still, = ev.evaluate([EvalJob(standing, 1)])
    finally:
        ev.close()
    assert still.ball_seen and still.touch_slot == -1 and still.touched_by == "not measured"
    assert abs(still.dx) < 0.02 and abs(still.dy) < 0.02  # seen where it was placed, to the sight's 0.01 m
    assert math.isnan(still.fitness)  # eq. 6.3 needs s_b, which the server cannot give
    lost, = _outcomes(replace(KICK, timeout=4.0), [EvalJob(SWING, 1)], world="server")  # fallen by 2.5 s
    assert lost.fell and not lost.ball_seen and math.isnan(lost.dx)
    line = describe(summarise([still, lost]))
    assert "first touch not measured" in line and "not seen to its end in 1 trials" in line
    assert describe(summarise([lost])).startswith("no distance: the ball not seen to its end in 1 of 1 trials (the "
                                                  "robot's vision lost it), falls 100%, largest turn ")
    assert lost.turn < math.radians(60)  # measured while it stood: a lying torso has no heading
    from nao_lab.tasks.kick import plot_distribution

    assert plot_distribution(tmp_path / "lost.png", [lost], "lost") is None  # nothing to draw, no traceback
    assert plot_distribution(tmp_path / "both.png", [still, lost], "both").exists()


def test_a_kicks_own_gains_play_its_episode():
    """A behaviour's PD gains (searched with its slots, recorded in its file) are what its kick is
    played with, as a get-up's are: otherwise a search's gains are genes that change nothing and
    its file records gains it was never played with."""
    soft = SlotBehaviour(SWING.slots, gains={"kp_legs": 60.0, "kd_legs": 1.0})
    world, own, after = _outcomes(KICK, [EvalJob(SWING, 1), EvalJob(soft, 1), EvalJob(SWING, 1)])
    same = lambda a, b: _plain(a) == _plain(b)  # noqa: E731
    assert not same(own, world)  # a third of the legs' stiffness: another kick
    assert same(after, world)  # and the next behaviour gets the world's gains back


def _plain(outcome) -> tuple:
    """An outcome's fields with NaN (an untargeted kick's error) made comparable."""
    from dataclasses import astuple

    return tuple("nan" if isinstance(v, float) and math.isnan(v) else v for v in astuple(outcome))
