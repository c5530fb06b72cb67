"""Kick rewards (eqs. 6.2-6.4, 7.2) against hand-worked numbers."""

from __future__ import annotations

import pytest

from nao_lab.rewards.kick import (KickReward, KickRewardSettings, KickTrace, SENSE, kick_distance, kick_gated_linear,
                                  kick_slot_gated, kick_sparse, target_distance)

STRAIGHT = KickTrace(dx=18.0, dy=1.0, touch_slot=2, slots=2)  # swung in the last slot
EARLY = KickTrace(dx=3.0, dy=0.5, touch_slot=1, slots=3)  # touched while leaning back
NEVER = KickTrace(dx=0.0, dy=0.0, touch_slot=0, slots=3)
AFTER = KickTrace(dx=2.0, dy=-2.0, touch_slot=4, slots=3)  # only touched after the behaviour (a fall)
AIMED = KickTrace(dx=9.0, dy=4.0, touch_slot=2, slots=2, ball_final=(9.2, 3.9), target=(12.2, -0.1))


def test_eq_6_2_distance():
    assert kick_distance(STRAIGHT) == pytest.approx(323.0)  # 18^2 - 1^2
    assert kick_distance(EARLY) == pytest.approx(8.75)  # 9 - 0.25
    assert kick_distance(AFTER) == pytest.approx(0.0)  # as far sideways as forward


def test_eq_6_3_slot_gated():
    assert kick_slot_gated(STRAIGHT) == pytest.approx(1 + 323 / 256)  # s_b = S: distance counts
    assert kick_slot_gated(EARLY) == pytest.approx(1 / 3)  # s_b / S, whatever the distance
    assert kick_slot_gated(NEVER) == pytest.approx(0.0)
    assert kick_slot_gated(AFTER) == pytest.approx(1.0)  # s_b > S: 1 + 0 / 256


def test_eq_6_4_sparse():
    assert kick_sparse(STRAIGHT) == pytest.approx(323 / 256)
    assert kick_sparse(EARLY) == pytest.approx(8.75 / 256)


def test_eq_7_2_target_distance_is_minimised():
    assert target_distance(AIMED) == pytest.approx(5.0)  # (3, 4) from the target
    assert SENSE["target_distance"] == -1.0 and SENSE["kick_slot_gated"] == 1.0
    with pytest.raises(ValueError, match="needs a target"):
        target_distance(STRAIGHT)


def test_eq_6_3_with_a_linear_distance_term():
    """Ours beside eq. 6.3: past the gate each metre of dx - |dy| adds the weight."""
    short = KickTrace(dx=3.0, dy=0.5, touch_slot=3, slots=3)
    assert kick_slot_gated(short) == pytest.approx(1 + 8.75 / 256)  # 1.0342: 0.023 a metre at 3 m
    assert kick_gated_linear(short, 0.1) == pytest.approx(1 + 8.75 / 256 + 0.25)  # + 0.1 x (3 - 0.5)
    assert kick_gated_linear(EARLY, 0.1) == pytest.approx(1 / 3)  # before the gate: eq. 6.3's s_b / S only
    assert kick_gated_linear(AFTER, 0.1) == pytest.approx(1.0)  # 1 + 0 / 256 + 0.1 x (2 - 2)
    assert KickRewardSettings(KickReward.kick_gated_linear, linear_weight=0.2).score(short) == pytest.approx(1.0342 + 0.5, abs=1e-4)
    with pytest.raises(ValueError, match="linear_weight"):
        KickRewardSettings(KickReward.kick_gated_linear, linear_weight=-1)
