"""The get-up task: an FC Portugal get-up stands; lying still ends early; fouls and hops are charged."""

from __future__ import annotations

from dataclasses import replace

import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.robot import build_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.getup import GetUpOutcome, GetUpSettings, check_reward, score, summarise
from nao_lab.rewards.getup import GetUpRewardSettings, GetUpTrace
from nao_lab.rewards.kick import KickRewardSettings
from tests.conftest import shared_file
from nao_lab.config import preset

FCP_JUDGED = dict(after_pose="bent_knees", after_move="direct", standing_height=0.507, stand_tolerance=0.03)
R0 = GetUpRewardSettings()


def _evaluator(referee=RefereeSettings(mode="simspark", tolerance=0.04), **task):
    spec = WorldSpec(0, preset("sim", "pybullet"), referee, ServerSettings(), GetUpSettings(**task))
    return SerialEvaluator(spec)


def test_fc_portugals_back_get_up_stands_as_on_the_server():
    behaviour = xml_io.load(shared_file("fcp", "behaviors", "slot", "r0", "Get_Up_Back.xml"), build_robot(0))
    behaviour = replace(behaviour, profile="linear")  # FC Portugal's engine
    ev = _evaluator(fall="back", **FCP_JUDGED)
    out = ev.task.run(behaviour, seed=0)
    ev.close()
    assert out.stood and out.fouls == 0
    assert 0.8 < out.dt < 2.0  # its 0.84 s of slots, then the stance
    assert out.fitness > 2.0  # eq. 5.7: > 2 means it stood
    assert 0.0 < out.sway < 0.52  # the stand's largest torso tilt, under the 30 deg of "upright"
    assert -1.0 < out.deepest < 0.05  # measured, not the "never judged" default


def test_a_behaviour_that_does_nothing_stays_down_and_ends_early():
    nothing = SlotBehaviour((Slot(0.2, {}),))
    ev = _evaluator(fall="back")
    out = ev.task.run(nothing, seed=0)
    ev.close()
    assert not out.stood and out.final_height < 0.1
    assert out.cycles < 300  # lying still for 1 s after the behaviour ends it, not the 10 s (500-cycle) timeout
    assert 1.0 < out.fitness < 1.2  # eq. 5.7's "did not stand" band, low


# The last key frame of a get-up that fell back mid-rise: hips spread, ankles rolled, hip yaw-pitch
# still on its way (best_getup_a.xml's failing trials, as sensed when its motion ended).
FOLDED = {"llj1": -40, "rlj1": -40, "llj2": 26, "rlj2": -26, "llj3": 20, "rlj3": 20, "llj4": -39, "rlj4": -39,
          "llj5": -2, "rlj5": -2, "llj6": -44, "rlj6": 44, "laj1": 13, "raj1": 13, "laj2": 50, "raj2": -50,
          "laj3": 24, "raj3": -24, "laj4": -82, "raj4": 82}


@pytest.mark.parametrize("move, fouls", [("direct", 1), ("harmonised", 0)])
def test_the_after_pose_folds_a_fallen_robots_legs_without_a_foul_when_harmonised(move, fouls):
    ev = _evaluator(RefereeSettings(), fall="back", after_move=move)  # the 2019 rule: 4 mm beyond resting overlap
    out = ev.task.run(SlotBehaviour((Slot(0.4, FOLDED),)), seed=0)
    referee = ev.task.env.sim.referee
    ev.close()
    assert not out.stood
    # direct: the hips reach zero before the ankles and the yaw-pitch, and the feet cut through each other
    assert out.fouls == fouls and [f.pair for f in referee.fouls] == [("lfoot", "rfoot")] * fouls
    assert (out.deepest > 0.004) == (move == "direct")


def test_penalties_lower_the_fitness():
    trace = GetUpTrace((0.06, 0.54), 0.54, True, 1.5, fouls=2, airborne=0.1)
    s = GetUpSettings(foul_penalty=0.5, airborne_penalty=2.0)
    fitness, reward = score(trace, s, R0)
    assert reward == pytest.approx(4.0) and fitness == pytest.approx(4.0 - 1.0 - 0.2)


def test_margin_penalties_cost_per_mm_and_per_radian():
    """Hand-worked: 3.5 mm deep with 2 mm free costs 1.5 mm x 0.2 = 0.3; 0.2 rad of sway x 1.0
    = 0.2; both off by default; a gap (negative depth) costs nothing."""
    trace = GetUpTrace((0.06, 0.54), 0.54, True, 1.5, deepest=0.0035, sway=0.2)
    s = GetUpSettings(near_foul_depth=0.002, near_foul_penalty=0.2, sway_penalty=1.0)
    assert score(trace, s, R0)[0] == pytest.approx(4.0 - 0.3 - 0.2)
    assert score(trace, GetUpSettings(), R0)[0] == pytest.approx(4.0)
    gap = GetUpTrace((0.06, 0.54), 0.54, True, 1.5, deepest=-0.01)
    assert score(gap, s, R0)[0] == pytest.approx(4.0)


def test_the_summary_gives_table_5_1_and_the_closest_call():
    """3 trials, 2 stood (1.2 s, 1.6 s), one foul; the deepest penetration 3.5 mm over the three."""
    def out(stood, dt, fouls, deepest):
        return GetUpOutcome(0.0, 0.0, stood, dt, 0.5, fouls, 0.0, 100, False, deepest, 0.0)

    f = summarise([out(True, 1.2, 0, 0.001), out(True, 1.6, 0, 0.0035), out(False, 2.0, 1, -1.0)])
    assert f["success_rate"] == pytest.approx(2 / 3) and f["duration_mean"] == pytest.approx(1.4)
    assert f["fouls_mean"] == pytest.approx(1 / 3) and f["penetration_max_mm"] == pytest.approx(3.5)
    assert f["fouls_mean_stood"] == 0.0  # the foul came in the trial that did not stand
    lo, hi = f["success_ci95"]
    assert lo < 2 / 3 < hi


def test_settings_refuse_unknown_values():
    with pytest.raises(ValueError, match="task.fall='sideways': choose one of back, front"):
        GetUpSettings(fall="sideways")
    with pytest.raises(ValueError, match="not a get-up reward"):
        check_reward(KickRewardSettings("kick_distance"))
    with pytest.raises(ValueError, match="task.after_move='slowly'"):
        GetUpSettings(after_move="slowly")
    with pytest.raises(ValueError, match="task.timeout=0"):
        GetUpSettings(timeout=0)
    with pytest.raises(ValueError, match="reward.gamma=1.5"):
        GetUpRewardSettings(gamma=1.5)


def test_score_passes_each_rewards_parameters_through():
    """Hand-worked, one parameter at a time (eq. 5.4-5.7 through ``score``):
    a robot that did not stand, head heights 0.2, 0.4 (n = 1), final 0.4 m:
    - eq. 5.7, gamma 0.98: 1 + (0.98 * 0.2 + 0.4) / (1.98 * 0.54) = 1.557426;
      gamma 0.5: 1 + (0.1 + 0.4) / (1.5 * 0.54) = 1.617284
    - standing_height 0.5 (eq. 5.4): 0.4 / 0.5 = 0.8 (0.54: 0.740741)
    - a stand at 1.5 s with the head 0.525 m: stands within tolerance 0.02 (2 + 3 / 1.5 = 4), not
      within 0.01 (eq. 5.6's 1 + 0.525 / 0.54 = 1.972222)
    - dt 12 s beyond timeout 10 (eq. 5.6): 10 / 12 = 0.833333; timeout 15: it stands, 2 + 3 / 12 = 2.25"""
    down = GetUpTrace((0.2, 0.4), 0.4, False, 1.0)
    assert score(down, GetUpSettings(), R0)[1] == pytest.approx(1.557426, abs=1e-6)
    assert score(down, GetUpSettings(), GetUpRewardSettings(gamma=0.5))[1] == pytest.approx(1.617284, abs=1e-6)
    final = GetUpRewardSettings("getup_final_height")
    assert score(down, GetUpSettings(), final)[1] == pytest.approx(0.740741, abs=1e-6)
    assert score(down, GetUpSettings(standing_height=0.5), final)[1] == pytest.approx(0.8)
    capped = GetUpRewardSettings("getup_time_capped")
    low = GetUpTrace((0.3, 0.525), 0.525, True, 1.5)
    assert score(low, GetUpSettings(), capped)[1] == pytest.approx(4.0)
    assert score(low, GetUpSettings(stand_tolerance=0.01), capped)[1] == pytest.approx(1.972222, abs=1e-6)
    late = GetUpTrace((0.3, 0.54), 0.54, True, 12.0)
    assert score(late, GetUpSettings(), capped)[1] == pytest.approx(0.833333, abs=1e-6)
    assert score(late, GetUpSettings(timeout=15.0), capped)[1] == pytest.approx(2.25)


def test_a_time_floor_stops_rewarding_speed():
    fast = GetUpTrace((0.06, 0.54), 0.54, True, 0.9)
    slow = GetUpTrace((0.06, 0.54), 0.54, True, 1.5)
    floor = GetUpSettings(time_floor=1.3)
    assert score(fast, floor, R0)[0] == pytest.approx(2 + 3 / 1.3)  # as fast as the floor, no faster
    assert score(slow, floor, R0)[0] == pytest.approx(2 + 3 / 1.5)  # slower than the floor: unchanged
    assert score(fast, GetUpSettings(), R0)[0] == pytest.approx(2 + 3 / 0.9)  # off by default
