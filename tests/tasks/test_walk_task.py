"""The walk task: a gait walks toward the target and the record says how; the environment's
return is the outcome's fitness; the steering turns toward a target off the heading; what the walk
cannot play is one line."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nao_lab import tasks
from nao_lab.behaviours.gait import GaitBehaviour
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.config import preset
from nao_lab.errors import NaoLabError
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.rewards.getup import GetUpRewardSettings
from nao_lab.rewards.walk import WalkRewardSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.walk import WalkSettings

# a slow, steady gait, by hand: it walks on both engines (0.13 m/s)
STEADY = GaitBehaviour({"sway": 6.0})


def _evaluator(engine="mujoco", reward=None, **task):
    spec = WorldSpec(0, preset("sim", engine), RefereeSettings(), ServerSettings(), WalkSettings(**task),
                     WalkRewardSettings(reward) if reward else None)
    return SerialEvaluator(spec)


@pytest.mark.parametrize("engine", ["mujoco", "pybullet_fast"])
def test_a_steady_gait_walks_toward_the_target_on_either_engine(engine):
    ev = _evaluator(engine, distance=1.0, timeout=10.0)
    out = ev.task.run(STEADY, seed=0)
    ev.close()
    assert not out.sim_failed and not out.fell
    assert out.arrived and out.success and 0.8 <= out.progress <= 1.0
    assert 0.1 < out.speed < 1.0 and out.time < 10.0
    assert out.deviation < 0.1 and out.fouls == 0
    assert out.fitness == pytest.approx(out.progress / out.time)  # eq. W.1, no penalty


def test_standing_still_gains_nothing_and_a_fall_is_judged_and_charged():
    ev = _evaluator(distance=2.0, timeout=2.0)
    still = ev.task.run(GaitBehaviour({"step_length": 0.0, "sway": 0.0, "step_height": 0.005, "arm_swing": 0.0}), seed=0)
    # a wild gait: long fast steps with a deep lean throw it over
    wild = ev.task.run(GaitBehaviour({"step_length": 0.2, "period": 0.24, "lean": 25.0, "ramp": 0.2}), seed=0)
    ev.close()
    assert not still.arrived and not still.fell and abs(still.progress) < 0.1 and still.cycles == 100
    assert wild.fell and not wild.success
    assert wild.fitness == pytest.approx(wild.progress / 2.0 - 0.5)  # over the time limit, less the fall's 0.5


def test_the_gait_steers_toward_a_target_off_its_heading():
    ev = _evaluator(distance=1.5, direction=30.0, timeout=12.0)
    out = ev.task.run(GaitBehaviour({"step_length": 0.06, "period": 0.5, "sway": 6.0, "steer": 1.5}), seed=0)
    end = ev.task.env.sim.last.torso_pos[:2] - ev.task.env.task.origin
    ev.close()
    assert out.arrived, out
    assert math.degrees(math.atan2(end[1], end[0])) > 15  # it went left, toward the target


def test_the_environments_return_is_the_outcomes_fitness_and_the_progress_sums():
    settings = WalkSettings(distance=1.0, timeout=3.0, clock_period=0.5)
    for reward, alive in (("walk_speed", 0.0), ("walk_progress", 0.0)):
        r = preset("reward", reward)
        from dataclasses import replace
        r = replace(r, alive_bonus=alive)
        env = tasks.make_env(settings, reward=r, robot=0, sim=preset("sim", "mujoco"), action_mode="targets")
        obs, _ = env.reset(seed=0)
        assert obs.shape == env.observation_space.shape  # joints, gyro, acc, height, up, target (3), clock (2)
        assert obs[-5] == pytest.approx(1.0, abs=0.02) and obs[-4] == pytest.approx(0.0, abs=0.05)  # 1 m ahead
        total, hold = 0.0, np.asarray(env.commanded)
        while True:
            obs, rew, term, trunc, info = env.step(hold)
            total += rew
            if term or trunc:
                break
        out = env.task.outcome
        env.close()
        assert trunc and not out.arrived and not out.fell
        assert total == pytest.approx(out.fitness, abs=1e-9)


def test_what_the_walk_cannot_play_is_one_line():
    with pytest.raises(NaoLabError, match="task=walk plays behaviour=gait or behaviour=neural, not behaviour=slots"):
        tasks.check_plays("walk", "slots")
    with pytest.raises(NaoLabError, match="task=getup plays behaviour=slots or behaviour=neural, not behaviour=gait"):
        tasks.check_plays("getup", "gait")
    with pytest.raises(ValueError, match="is not a walk reward"):
        tasks.check(WalkSettings(), GetUpRewardSettings(), 0)
    with pytest.raises(ValueError, match="a walk starts standing"):
        WalkSettings(start_pose="lying_face_up")
    with pytest.raises(ValueError, match="arrive_radius=2.0 must be below task.distance=1.0"):
        WalkSettings(distance=1.0, arrive_radius=2.0)
    ev = _evaluator(distance=1.0, timeout=1.0)
    with pytest.raises(ValueError, match="plays a gait"):
        ev.task.run(SlotBehaviour((Slot(0.1, {}),)), seed=0)
    ev.close()
