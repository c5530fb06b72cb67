"""The kick task: the scene is checked, a swing through the ball sends it forward, the record
holds the touch slot, falls, fouls; targets for the targeted kick."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.config import preset
from nao_lab.optimisers.evaluator import EvalJob, SerialEvaluator, WorldSpec
from nao_lab.rewards.kick import KickTrace
from nao_lab.robot import build_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks import summarise
from nao_lab.tasks.kick import KickSettings, check_placement, check_reward, score
from nao_lab.rewards.getup import GetUpRewardSettings
from nao_lab.rewards.kick import KickRewardSettings

R6 = KickRewardSettings()  # eq. 6.3, the kick's own

# A crude right-leg kick from the bent-knee stance: lift the knee back, then swing the leg
# through with the hip (hip pitch positive = thigh forward) while the knee straightens.
SWING = SlotBehaviour((
    Slot(0.2, {"rlj3": 40.0, "rlj4": -110.0, "rlj5": 45.0, "llj2": 8.0, "rlj2": 8.0, "llj6": -8.0, "rlj6": -8.0}),
    Slot(0.1, {"rlj3": 75.0, "rlj4": -10.0, "rlj5": 0.0}),
), profile="linear")


def _evaluator(reward=None, **task):
    spec = WorldSpec(0, preset("sim", "pybullet_fast"), RefereeSettings(penalty="record"), ServerSettings(),
                     KickSettings(**task), KickRewardSettings(reward) if reward else None)
    return SerialEvaluator(spec)


def test_a_swing_through_the_ball_sends_it_forward():
    ev = _evaluator(ball_offset=(0.13, 0.0), timeout=6.0)
    out = ev.task.run(SWING, seed=0)
    ball = ev.task.env.sim.last.ball_pos
    ev.close()
    assert out.touch_slot in (1, 2, 3) and out.touched_by == "rfoot"
    assert out.dx > 0.3  # forward, well beyond a push
    assert math.isfinite(out.fitness) and not out.sim_failed
    assert np.hypot(*ball[:2]) > 0.3  # the ball really moved in the world
    # the crude swing throws the robot over: the torso's largest tilt shows it
    assert out.sway > 0.01 and out.fell == (out.sway > math.radians(60))
    assert out.deepest > -1.0  # the referee saw boxes meet (the margin is recorded)


def test_doing_nothing_leaves_the_ball_and_ends_early():
    ev = _evaluator()
    out = ev.task.run(SlotBehaviour((Slot(0.1, {}),)), seed=0)
    ev.close()
    assert out.touch_slot == 0 and abs(out.dx) < 1e-3 and abs(out.dy) < 1e-3
    assert not out.fell and out.fouls == 0
    assert out.cycles < 60  # half a second after the behaviour, not the 15 s timeout
    assert out.fitness == pytest.approx(0.0)  # eq. 6.3 with s_b = 0


def test_scene_refuses_bad_placements():
    robot = build_robot(0)
    check_placement(robot, KickSettings())  # the default is fine
    with pytest.raises(ValueError, match="puts the ball inside the robot's"):
        check_placement(robot, KickSettings(ball_offset=(0.05, 0.0)))
    with pytest.raises(ValueError, match="off the 30 x 20 m field"):
        check_placement(robot, KickSettings(robot_position=(16.0, 0.0)))
    with pytest.raises(ValueError, match="ball at field"):
        check_placement(robot, KickSettings(robot_position=(14.9, 0.0)))
    with pytest.raises(ValueError, match="not a kick reward"):
        check_reward(KickSettings(), GetUpRewardSettings())
    with pytest.raises(ValueError, match="targeted_kick"):
        check_reward(KickSettings(), KickRewardSettings("target_distance"))
    with pytest.raises(ValueError, match="task.after_move='gently'"):
        KickSettings(after_move="gently")
    with pytest.raises(ValueError, match="task.ball_offset=.* must have 2 values"):
        KickSettings(ball_offset=(0.1, 0.0, 0.0))


def test_fall_and_foul_penalties():
    s = KickSettings(foul_penalty=1.0, fall_penalty=0.5)
    fitness, reward = score(KickTrace(16.0, 0.0, 2, 2, fell=True, fouls=1), s, R6)
    assert reward == pytest.approx(2.0) and fitness == pytest.approx(0.5)


def test_margin_penalties_cost_per_mm_and_per_radian():
    """Hand-worked: a 16 m straight kick (eq. 6.3: 2.0) 3 mm beyond resting overlap with 1 mm
    free costs 2 mm x 0.5 = 1.0, 0.3 rad of tilt x 2.0 = 0.6, a 0.5 rad turn x 0.4 = 0.2; all off
    by default."""
    trace = KickTrace(16.0, 0.0, 2, 2, deepest=0.003, sway=0.3, turn=0.5)
    s = KickSettings(near_foul_depth=0.001, near_foul_penalty=0.5, sway_penalty=2.0, turn_penalty=0.4)
    assert score(trace, s, R6)[0] == pytest.approx(2.0 - 1.0 - 0.6 - 0.2)
    assert score(trace, KickSettings(), R6)[0] == pytest.approx(2.0)
    with pytest.raises(ValueError, match="sway_penalty"):
        KickSettings(sway_penalty=-1.0)
    with pytest.raises(ValueError, match="turn_penalty"):
        KickSettings(turn_penalty=-1.0)


def test_the_summary_gives_the_closest_calls():
    """Two kicks: 2 and 4 m, tilts 0.1 and 0.3 rad, deepest 1.5 mm and a gap."""
    from nao_lab.tasks.kick import KickOutcome
    outs = [KickOutcome(1.0, 1.0, 2.0, 0.0, 3, False, 0, 100, False, deepest=0.0015, sway=0.1),
            KickOutcome(1.0, 1.0, 4.0, 0.0, 3, False, 0, 100, False, deepest=-0.02, sway=0.3)]
    f = summarise(KickSettings(), outs)
    assert f["distance_mean"] == pytest.approx(3.0) and f["penetration_max_mm"] == pytest.approx(1.5)
    assert f["sway_mean_deg"] == pytest.approx(math.degrees(0.2))
    assert f["turn_mean_deg"] == 0.0  # neither turned


def test_targeted_kick_draws_targets_in_the_box_or_takes_the_given_one():
    ev = _evaluator(name="targeted_kick", reward="target_distance", target_box=(2.0, 3.0, 4.0, 5.0))
    nothing = SlotBehaviour((Slot(0.1, {}),))
    drawn = [ev.task.run(nothing, seed=k) for k in range(3)]
    fixed = ev.task.run(nothing, seed=0, target=(6.0, -1.0))
    ev.close()
    for o in drawn:
        assert 2.0 <= o.target[0] <= 3.0 and 4.0 <= o.target[1] <= 5.0
        # the ball did not move: the error is the target's distance from where the ball lies
        assert o.error == pytest.approx(math.hypot(o.target[0] - 0.2, o.target[1] + 0.108), abs=0.01)
        assert o.fitness == pytest.approx(-o.error)  # minimised: fitness is the negative distance
    assert len({o.target for o in drawn}) == 3
    assert fixed.target == (6.0, -1.0)
    figures = summarise(KickSettings(name="targeted_kick"), drawn)
    errors = sorted(o.error for o in drawn)
    assert len(set(errors)) == 3 and figures["error_median"] == pytest.approx(errors[1])  # three: the middle one
    assert figures["error_mean"] == pytest.approx((errors[0] + errors[1] + errors[2]) / 3)


def test_targeted_kick_environment_observes_ball_and_target_and_scores_an_untouched_ball_at_its_end():
    from gymnasium.utils.env_checker import check_env

    from nao_lab.envs.nao_env import NaoEnv
    from nao_lab.tasks.kick import KickEpisode, target_grid

    s = KickSettings(name="targeted_kick")
    env = NaoEnv(sim=preset("sim", "pybullet_fast"), start_pose="standing_bent_knees", ball=True, task=KickEpisode(s),
                 max_cycles=20)
    obs, _ = env.reset(seed=0, options={"target": (10.0, 5.0)})
    n = len(env.robot.joints) + 6
    assert obs.shape == (n + 1 + 3 + 2 + 2,)
    assert obs[n] == pytest.approx(0.50, abs=0.03)  # head height in the bent-knee stance
    assert obs[n + 1:n + 3] == pytest.approx([0.20, -0.108], abs=0.01)  # the ball before the right foot
    assert obs[n + 4:n + 6] == pytest.approx([10.0, 5.0], abs=0.02)  # the target, as the robot sees it
    assert obs[n + 6:n + 8] == pytest.approx([9.8, 5.108], abs=0.02)  # and from the ball
    assert target_grid((0, 15, 0, 10), 3, 2) == [(2.5, 2.5), (2.5, 7.5), (7.5, 2.5), (7.5, 7.5), (12.5, 2.5), (12.5, 7.5)]
    hold = env.commanded.copy()  # a policy holding the start pose: the ball stays put
    rewards = []
    for _ in range(20):
        _, r, terminated, truncated, info = env.step(hold)
        rewards.append(r)
        if terminated or truncated:
            break
    assert truncated and not terminated
    error = env.task.outcome.error  # the untouched ball is scored on the truncating step: its distance
    assert error == pytest.approx(math.hypot(10.0 - 0.2, 5.0 + 0.108), abs=0.02)
    assert rewards[-1] == pytest.approx(-error) and rewards[:-1] == [0.0] * 19
    assert info["reward_target_distance"] == pytest.approx(-error)
    check_env(env, skip_render_check=True)
    env.close()


def test_the_ball_rolling_on_alone_ends_where_the_whole_world_takes_it():
    full = _evaluator(ball_offset=(0.13, 0.0), rollout_distance=0.0)
    alone = _evaluator(ball_offset=(0.13, 0.0), rollout_distance=0.6)
    a, b = full.task.run(SWING, seed=0), alone.task.run(SWING, seed=0)
    full.close(), alone.close()
    assert a.touch_slot == b.touch_slot and a.fell == b.fell and a.fouls == b.fouls
    assert b.dx == pytest.approx(a.dx, abs=0.02) and b.dy == pytest.approx(a.dy, abs=0.02)
    assert a.dx > 1.0  # it really rolled


class _Contacts:
    """A world whose ball touches the given bodies (KickWatch reads only that)."""

    def __init__(self, *bodies):
        self.bodies = bodies

    def ball_contacts(self):
        return self.bodies


def test_only_the_kicking_foots_first_touch_is_a_kick_when_asked():
    from nao_lab.tasks.kick import KickWatch, TouchBy

    feet = {"lfoot", "rfoot"}
    either = KickWatch(KickSettings(), feet, 0.36)
    either.touch(_Contacts("lfoot"), 2)
    assert (either.touch_slot, either.touched_by, either.touched) == (2, "lfoot", True)
    strict = KickWatch(KickSettings(touch_by=TouchBy.kicking_foot), feet, 0.36)
    strict.touch(_Contacts("rtibia"), 1)  # not a foot: nothing yet
    assert not strict.touched
    strict.touch(_Contacts("lfoot"), 2)  # the support foot first: no kick, and it stays so
    strict.touch(_Contacts("rfoot"), 3)
    assert (strict.touch_slot, strict.touched_by, strict.touched) == (0, "lfoot", True)
    both = KickWatch(KickSettings(touch_by="kicking_foot"), feet, 0.36)
    both.touch(_Contacts("lfoot", "rfoot"), 4)  # both at once: the kicking foot's
    assert (both.touch_slot, both.touched_by) == (4, "rfoot")
    with pytest.raises(ValueError, match="touch_by"):
        KickSettings(touch_by="shin")


def test_the_summary_counts_which_foot_met_the_ball():
    from nao_lab.tasks.kick import KickOutcome
    outs = [KickOutcome(1.0, 1.0, 2.0, 0.0, 3, False, 0, 100, False, touched_by="rfoot"),
            KickOutcome(0.0, 0.0, 1.0, 0.0, 0, True, 0, 100, False, touched_by="lfoot"),
            KickOutcome(0.0, 0.0, 0.0, 0.0, 0, False, 0, 100, False)]
    f = summarise(KickSettings(), outs)
    assert f["touched_by_counts"] == {"lfoot": 1, "none": 1, "rfoot": 1}
    assert f["clean_rate"] == pytest.approx(1 / 3)  # the left-foot kick scored s_b = 0: not clean


@pytest.mark.parametrize("sim, file", [("pybullet", "best_kick_pybullet.xml"), ("mujoco", "best_kick.xml")])
def test_a_trial_ends_as_it_ends_alone_whatever_its_world_played_before(sim, file):
    """A worker reuses its world (and its roll-out world) from trial to trial: a trial's outcome
    must be the one it has in a fresh world, or an evaluation's figures would depend on which
    worker played which trial before (MuJoCo's roll-out once kept its solver's warm start)."""
    from pathlib import Path

    from nao_lab.behaviours import xml_io

    spec = WorldSpec(0, preset("sim", sim), RefereeSettings(penalty="off"),
                     ServerSettings(beam_noise_xy=0.01, beam_noise_angle=2.0, noise_joint=0.2, noise_command=0.05),
                     KickSettings(ball_noise=0.01), R6)
    kick = xml_io.load(Path(__file__).parents[2] / "experiments/kick" / file, build_robot(0))
    used = SerialEvaluator(spec)
    try:
        after = [o.dx for o in used.evaluate([EvalJob(kick, s) for s in (100, 101, 102)])][-1]
    finally:
        used.close()
    fresh = SerialEvaluator(spec)
    try:
        alone = fresh.evaluate([EvalJob(kick, 102)])[0].dx
    finally:
        fresh.close()
    assert after == alone and after > 1.0  # it kicked, and to the last bit as alone
