"""The walk's rewards (W.1-W.4), each against a number worked by hand."""

from __future__ import annotations

import pytest

from nao_lab.rewards.walk import (WalkReward, WalkRewardSettings, WalkTrace, deviation_cost, effort_cost, walk_progress,
                                  walk_speed)


def test_w1_is_the_speed_toward_the_target_over_the_time_it_took_or_the_limit():
    # arrived: 4.8 m in 8 s is 0.6 m/s; a fall at 2 m scores it over the 20 s limit: 0.1 m/s
    assert walk_speed(WalkTrace(progress=4.8, time=8.0, arrived=True)) == pytest.approx(0.6)
    assert walk_speed(WalkTrace(progress=2.0, time=20.0, arrived=False)) == pytest.approx(0.1)
    assert walk_speed(WalkTrace(progress=-0.5, time=20.0, arrived=False)) == pytest.approx(-0.025)  # walked away


def test_w2_is_the_progress_and_w3_w4_the_weighted_costs():
    t = WalkTrace(progress=3.0, time=20.0, arrived=False, deviation=0.25, effort=4.0)
    assert walk_progress(t) == 3.0
    assert deviation_cost(t, 2.0) == pytest.approx(-0.5)  # 2 per m x 0.25 m
    assert effort_cost(t, 0.01) == pytest.approx(-0.04)  # 0.01 per (rad/s)^2 x 4


def test_a_rewards_score_adds_its_weighted_terms_to_its_equation():
    t = WalkTrace(progress=4.8, time=8.0, arrived=True, deviation=0.1, effort=2.0)
    r = WalkRewardSettings(name="walk_speed", deviation_weight=1.0, effort_weight=0.05, alive_bonus=0.0)
    assert r.score(t) == pytest.approx(0.6 - 0.1 - 0.1)
    assert not r.per_step
    progress = WalkRewardSettings(name=WalkReward.walk_progress, deviation_weight=0.0, effort_weight=0.0, alive_bonus=0.0)
    assert progress.per_step and progress.score(t) == pytest.approx(4.8)
