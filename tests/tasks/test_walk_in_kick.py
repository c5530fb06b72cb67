"""The walk-in kick (task.approach=walk): the robot walks to the ball with a gait and the slots take
over at the switch; the switch is searched with the slots and recorded in the kick's file."""

from __future__ import annotations


import numpy as np
import pytest

from nao_lab import tasks
from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.config import preset
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.robot import robot_of
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.kick import KickSettings, _passes

GAIT = "experiments/walk/hand_gait.xml"


def _walk_in(**task):
    s = KickSettings(approach="walk", approach_gait=GAIT, **task)
    return SerialEvaluator(WorldSpec(0, preset("sim", "mujoco"), RefereeSettings(), ServerSettings(), s, None))


def test_the_robot_walks_to_the_ball_and_the_slots_take_over_at_the_switch():
    ev = _walk_in(approach_distance=(1.0, 1.0), switch_distance=0.12, switch_phase=0.5, timeout=2.0)
    env = ev.task.env
    hold = SlotBehaviour((Slot(0.3, {}),))  # the slots only hold: the switch is what is tested
    out = ev.task.run(hold, seed=0)
    episode = env.task
    start_ball = episode.scene.ball_start
    walked = float(np.linalg.norm(env.sim.last.torso_pos[:2] - episode.scene.origin))
    kicked_from = episode._ball_start
    ev.close()
    assert not episode.settling  # the walk ended at the switch, not at the approach's timeout
    assert 0.8 < walked < 1.3  # it walked the metre to the ball
    assert np.allclose(kicked_from[:2], start_ball[:2], atol=0.02)  # the walk did not kick the ball on
    assert out.touch_slot in (0, 1, 2) and not out.fell


def test_the_switch_phase_wraps_with_the_stride():
    assert _passes(0.1, 0.2, 0.15) and not _passes(0.1, 0.2, 0.25)
    assert _passes(0.95, 0.05, 0.0) and _passes(0.95, 0.05, 0.97) and not _passes(0.95, 0.05, 0.5)


def test_the_switch_is_searched_with_the_slots_and_decoded_into_the_behaviour():
    robot = robot_of(0)
    enc = SlotEncoding(robot, 1, switch={"distance": (0.0, 0.4), "phase": (0.0, 1.0)})
    assert enc.names[-2:] == ["switch.distance", "switch.phase"]
    b = enc.decode(np.concatenate([np.full(enc.dimension - 2, 0.5), [0.25, 0.5]]))
    assert b.switch == pytest.approx({"distance": 0.1, "phase": 0.5})
    again = enc.encode(b)
    assert again[-2:] == pytest.approx([0.25, 0.5])


def test_what_a_walk_in_cannot_play_is_one_line():
    with pytest.raises(ValueError, match="is a slot kick's"):
        tasks.check(KickSettings(approach="walk", approach_gait=GAIT), None, robot_of(0), neural=True)
    with pytest.raises(ValueError, match="task.approach_gait=nowhere.xml: no such file"):
        tasks.check(KickSettings(approach="walk", approach_gait="nowhere.xml"), None, robot_of(0))
    with pytest.raises(ValueError, match=r"approach_distance=\[2.0, 1.0\] must be \[min, max\]"):
        KickSettings(approach_distance=(2.0, 1.0))
    assert KickSettings(approach="walk", approach_gait=GAIT).draws  # the ball's distance is drawn per trial
    assert not KickSettings(approach="walk", approach_gait=GAIT).noiseless().draws


def test_a_search_from_a_walk_in_kick_file_starts_from_its_recorded_switch():
    # the file records its switch as task.switch_*; a search seeded by it (behaviour.init_file) must
    # start there, not at the middle of behaviour.switch's box (it did: the padded init lost them)
    robot = robot_of(0)
    text = ('<behavior name="k" type="SlotBehavior" task.switch_distance="0.02" task.switch_phase="0.75">'
            '<slot delta="0.1"><move id="rleg3" angle="20"/></slot></behavior>')
    init = xml_io.loads(text, robot)
    start = {j: 0.0 for j in robot.joint_names}
    enc = SlotEncoding(robot, 2, init=init, search_all=True, start=start,
                       switch={"distance": (0.0, 0.4), "phase": (0.0, 1.0)})
    assert enc.decode(enc.initial()).switch == pytest.approx({"distance": 0.02, "phase": 0.75})
