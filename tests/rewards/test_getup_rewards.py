"""Get-up rewards (eqs. 5.4-5.7) against hand-worked numbers."""

from __future__ import annotations

import pytest

from nao_lab.rewards.getup import (GetUpTrace, getup_discounted, getup_final_height, getup_time,
                                   getup_time_capped)

STOOD = GetUpTrace(heights=(0.06, 0.3, 0.54), final_height=0.54, stood=True, dt=1.5)
SAT_UP = GetUpTrace(heights=(0.06, 0.16, 0.27), final_height=0.27, stood=False, dt=2.0)
TOO_SLOW = GetUpTrace(heights=(0.06, 0.1), final_height=0.1, stood=False, dt=12.0)
TALL = GetUpTrace(heights=(0.06, 0.6), final_height=0.6, stood=True, dt=2.0)


def test_eq_5_4_final_height():
    assert getup_final_height(STOOD) == pytest.approx(1.0)
    assert getup_final_height(SAT_UP) == pytest.approx(0.5)  # 0.27 / 0.54
    assert getup_final_height(TOO_SLOW) == pytest.approx(0.1 / 0.54)
    assert getup_final_height(TALL) == pytest.approx(1.0)  # min(0.54, 0.6)


def test_eq_5_5_time():
    assert getup_time(STOOD) == pytest.approx(3.0)  # 1 + 3 / 1.5
    assert getup_time(SAT_UP) == pytest.approx(0.5)
    assert getup_time(TALL) == pytest.approx(2.5)  # 1 + 3 / 2


def test_eq_5_6_time_capped():
    assert getup_time_capped(STOOD) == pytest.approx(4.0)  # 2 + 3 / 1.5
    assert getup_time_capped(SAT_UP) == pytest.approx(1.5)  # 1 + 0.27 / 0.54
    assert getup_time_capped(TOO_SLOW) == pytest.approx(10 / 12)


def test_eq_5_7_discounted():
    assert getup_discounted(STOOD) == pytest.approx(4.0)
    # weights g^(n-i) = 0.98^2, 0.98, 1: (0.9604*0.06 + 0.98*0.16 + 0.27) / (2.9404*0.54) = 0.484424 / 1.587816
    assert getup_discounted(SAT_UP) == pytest.approx(1 + 0.484424 / 1.587816)
    assert getup_discounted(TOO_SLOW) == pytest.approx(10 / 12)
    # a smaller discount weighs the final height more
    assert getup_discounted(SAT_UP, gamma=0.5) > getup_discounted(SAT_UP, gamma=0.98)


def test_standing_needs_the_height_not_only_the_flag():
    low = GetUpTrace(heights=(0.06, 0.4), final_height=0.4, stood=True, dt=1.0)
    assert getup_time_capped(low) == pytest.approx(1 + 0.4 / 0.54)
    assert getup_time_capped(low, standing=0.41) == pytest.approx(2 + 3.0)  # within 2 cm of 0.41


def test_eq_5_8_height_per_step():
    from nao_lab.rewards.getup import getup_height

    assert getup_height(0.27) == pytest.approx(0.5)  # 0.27 / 0.54
    assert getup_height(0.60) == 1.0  # capped at standing
    assert getup_height(0.0) == 0.0


def test_eq_5_9_progress_per_step():
    from nao_lab.rewards.getup import getup_progress

    assert getup_progress(0.30, 0.25, standing=False) == 1.0  # a new best
    assert getup_progress(0.25, 0.25, standing=False) == -1.0  # equal is no progress
    assert getup_progress(0.20, 0.25, standing=False) == -1.0
    assert getup_progress(0.10, 0.60, standing=True) == 2.0  # standing, whatever the heights
    assert getup_progress(0.58, 0.56, standing=False) == -1.0  # both above standing: capped equal


def test_eq_5_10_progress_delta_per_step():
    from nao_lab.rewards.getup import getup_progress_delta

    # h 0.378 m against a best of 0.27 m: shares 0.7 and 0.5, d = 0.2
    assert getup_progress_delta(0.378, 0.27, standing=False) == pytest.approx(1.2)
    assert getup_progress_delta(0.27, 0.378, standing=False) == pytest.approx(-1.2)
    assert getup_progress_delta(0.27, 0.27, standing=False) == pytest.approx(-1.0)
    assert getup_progress_delta(0.1, 0.5, standing=True) == 2.0


def test_the_shaping_terms_by_hand():
    import numpy as np

    from nao_lab.rewards.getup import joint_speed_cost, upright

    assert upright(0.5) == 0.5  # the torso 60 degrees off vertical
    # two joints at 57.2958 deg/s (1 rad/s) and 0: mean of squares (1 + 0) / 2
    assert joint_speed_cost(np.array([np.degrees(1.0), 0.0])) == pytest.approx(0.5)


def test_a_reward_setting_is_per_step_or_scores_an_episode_never_both():
    from nao_lab.rewards.getup import GetUpRewardSettings

    r = GetUpRewardSettings(name="getup_progress_delta")
    assert r.per_step and r.step(0.378, 0.27, False, 0.54) == pytest.approx(1.2)
    assert GetUpRewardSettings(name="getup_height").step(0.27, 0.5, False, 0.54) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="paid per step"):
        r.score(GetUpTrace((0.3,), 0.3, False, 1.0), 0.54, 0.02, 10.0)
    assert not GetUpRewardSettings().per_step  # eq. 5.7: one score for the episode
    with pytest.raises(ValueError, match="must be >= 0"):
        GetUpRewardSettings(upright_weight=-0.1)


def test_the_rest_of_a_stand_is_paid_at_the_standing_rate():
    """``stand_to_timeout`` (ours): a stand with 400 cycles left pays what 400 standing cycles
    would have: eq. 5.8 1 each, eq. 5.9 / 5.10 2 each; a reward paid once has no rest to pay."""
    from nao_lab.rewards.getup import GetUpRewardSettings

    assert GetUpRewardSettings(name="getup_height").rest_of_stand(400, 0.54) == pytest.approx(400.0)
    assert GetUpRewardSettings(name="getup_progress").rest_of_stand(3, 0.54) == pytest.approx(6.0)
    assert GetUpRewardSettings(name="getup_progress_delta").rest_of_stand(0, 0.54) == 0.0
    with pytest.raises(ValueError, match="stand_to_timeout is for the per-step rewards"):
        GetUpRewardSettings().rest_of_stand(10, 0.54)
