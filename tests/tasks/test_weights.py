"""Issue 26, item 5: one definition per task, so every weight moves the slot episode's fitness and
the environment's return together. A slot behaviour's trial is played through its task's episode
(a ``NaoEnv`` task); a recorder sums the rewards the environment paid on its steps. For every
weight of every task the return equals the outcome's fitness, and the weight changes both."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.config import preset
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.rewards.getup import GetUpRewardSettings
from nao_lab.rewards.kick import KickRewardSettings
from nao_lab.robot.model import build_robot
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.getup import GetUpSettings
from nao_lab.tasks.kick import KickSettings
from tests.conftest import ROOT

FAST = preset("sim", "pybullet_fast")


class Returns:
    """A recorder: the rewards the environment paid, summed over an episode's steps."""

    def on_reset(self, r) -> None:
        self.total = 0.0

    def after_step(self, r) -> None:
        self.total += sum(r.reward_terms.values())

    def on_episode_end(self, r) -> None:
        pass


def _played(task, reward, behaviour, seed: int, target=None, sim=FAST):
    """(the environment's return, the outcome) of one slot trial."""
    ev = SerialEvaluator(WorldSpec(0, sim, RefereeSettings(), ServerSettings(noise_command=0.05), task, reward))
    returns = Returns()
    try:
        ev.task.env.hooks.subscribe(returns)
        outcome = ev.task.run(behaviour, seed) if target is None else ev.task.run(behaviour, seed, target=target)
    finally:
        ev.close()
    return returns.total, outcome


def _flail(seed: int, slots: int = 6, delta: float = 0.12) -> SlotBehaviour:
    """Random key frames across the league ranges: falls, fouls, hops and tilts to weigh."""
    robot, rng = build_robot(0), np.random.default_rng(seed)
    joints = robot.controlled_joints
    lo = np.degrees([robot.joint[n].lower for n in joints])
    hi = np.degrees([robot.joint[n].upper for n in joints])
    return SlotBehaviour(tuple(Slot(delta, dict(zip(joints, rng.uniform(lo, hi).round(1)))) for _ in range(slots)))


def _each_weight_moves_both(task, reward, weights, behaviour, seed, measured, target=None, sim=FAST):
    base, o = _played(task, reward, behaviour, seed, target, sim)
    assert base == pytest.approx(o.fitness, abs=1e-9)
    for measure in measured:  # each weight below has something to weigh
        assert getattr(o, measure) > 0, measure
    for change in weights:
        t = replace(task, **{k: v for k, v in change.items() if hasattr(task, k)})
        r = replace(reward, **{k: v for k, v in change.items() if not hasattr(task, k)})
        ret, moved = _played(t, r, behaviour, seed, target, sim)
        assert ret == pytest.approx(moved.fitness, abs=1e-9), change  # the return is the fitness
        assert moved.fitness != pytest.approx(o.fitness, abs=1e-6), change  # and the weight moved both


def test_every_get_up_weight_moves_the_slot_fitness_and_the_return_together():
    flail = _flail(10, delta=0.06)  # fast swings from the front: fouls, hops, near fouls
    task = GetUpSettings(fall="front", timeout=2.0, near_foul_depth=0.0)
    weights = [{"foul_penalty": 2.0}, {"airborne_penalty": 7.0}, {"near_foul_penalty": 0.3}, {"gamma": 0.9}]
    _each_weight_moves_both(task, GetUpRewardSettings(), weights, flail, 3, ("fouls", "airborne", "deepest"))
    # a stand: the time floor and the sway weigh the committed get-up (the discount weighs a robot that did not stand)
    getup = xml_io.load(ROOT / "experiments" / "getup" / "best_getup_a.xml")
    stands = GetUpSettings(after_move="harmonised")
    weights = [{"sway_penalty": 2.0}, {"time_floor": 1.8}]
    _each_weight_moves_both(stands, GetUpRewardSettings(), weights, getup, 3, ("sway", "dt"), sim=preset("sim", "pybullet"))


@pytest.mark.parametrize("name", ["kick", "targeted_kick"])
def test_every_kick_weight_moves_the_slot_fitness_and_the_return_together(name):
    kick = xml_io.load(ROOT / "experiments" / "kick" / "best_kick_pybullet.xml")
    task = KickSettings(name=name, timeout=3.0, near_foul_depth=0.0, fall_watch=2.0)
    reward = KickRewardSettings("target_distance" if name == "targeted_kick" else "kick_gated_linear")
    target = (5.0, 1.0) if name == "targeted_kick" else None
    weights = [{"sway_penalty": 1.5}, {"near_foul_penalty": 0.4}, {"turn_penalty": 2.0}]
    if name == "kick":
        weights.append({"linear_weight": 0.5})
    _each_weight_moves_both(task, reward, weights, kick, 4, ("sway", "deepest", "turn"), target)
    # flailing, the robot falls and fouls
    falls = [{"fall_penalty": 3.0}, {"foul_penalty": 2.5}]
    _each_weight_moves_both(replace(task, settle_time=0.0), reward, falls, _flail(7), 4, ("fell", "fouls"), target)
