"""Playing slot behaviours: profiles, timing, unlisted joints, clamping."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nao_lab.behaviours.slots import Slot, SlotBehaviour, SlotPlayer
from nao_lab.robot import build_robot

R = build_robot(0)
KNEE = R.joint_names.index("llj4")
HIP = R.joint_names.index("llj3")


def _play(behaviour, profile, cycles):
    from dataclasses import replace

    p = SlotPlayer(replace(behaviour, profile=profile), R, 0.02)
    p.start(np.zeros(len(R.joints)))
    return np.degrees([p.targets() for _ in range(cycles)]), p


def test_linear_follows_fc_portugals_formula():
    b = SlotBehaviour((Slot(0.1, {"llj3": 50.0}),))
    out, p = _play(b, "linear", 5)
    # progress = (elapsed + 0.02) / delta: 0.2, 0.4, ..., 1.0
    assert out[:, HIP] == pytest.approx([10, 20, 30, 40, 50])
    assert p.done


def test_sinusoidal_follows_the_dissertation():
    b = SlotBehaviour((Slot(0.1, {"llj3": 50.0}),))
    out, _ = _play(b, "sinusoidal", 5)
    expected = [50 * (1 - math.cos(math.pi * t / 0.1)) / 2 for t in (0.02, 0.04, 0.06, 0.08, 0.1)]
    assert out[:, HIP] == pytest.approx(expected)


def test_deltas_that_are_not_cycle_multiples():
    b = SlotBehaviour((Slot(0.03, {"llj3": 30.0}), Slot(0.05, {"llj3": 0.0})))
    assert b.cycles(0.02) == 2 + 3
    out, p = _play(b, "linear", 5)
    assert out[0, HIP] == pytest.approx(20.0) and out[1, HIP] == pytest.approx(30.0)
    assert out[4, HIP] == pytest.approx(0.0) and p.done


def test_unlisted_joints_keep_their_previous_target():
    b = SlotBehaviour((Slot(0.04, {"llj3": 40.0, "llj4": -40.0}), Slot(0.04, {"llj3": 0.0})))
    out, _ = _play(b, "linear", 4)
    assert out[3, HIP] == pytest.approx(0.0)
    assert out[2, KNEE] == pytest.approx(-40.0) and out[3, KNEE] == pytest.approx(-40.0)


def test_clamped_when_sent_but_interpolated_from_the_unclamped_target():
    b = SlotBehaviour((Slot(0.02, {"llj3": 200.0}), Slot(0.04, {"llj3": 0.0})))
    out, _ = _play(b, "linear", 3)
    assert out[0, HIP] == pytest.approx(100.0)  # the range's top
    assert out[1, HIP] == pytest.approx(100.0)  # halfway from 200, not from 100
    assert out[2, HIP] == pytest.approx(0.0)


def test_unknown_profile_and_joint_are_refused():
    with pytest.raises(ValueError, match="behaviour.profile"):
        SlotBehaviour((Slot(0.1, {}),), profile="cubic")
    with pytest.raises(ValueError, match="llj7"):
        SlotPlayer(SlotBehaviour((Slot(0.1, {"llj7": 1.0}),)), R, 0.02)


def _move(mode, q0, pose):
    from nao_lab.behaviours.slots import PoseMove

    m = PoseMove.for_robot(R, pose, 0.02, mode)
    return np.array([m.targets(q0) for _ in range(12)])


def test_a_harmonised_move_brings_each_limbs_joints_in_together():
    step = math.degrees(R.joints[0].max_speed) * 0.02  # degrees per cycle at the speed limit (8.04)
    q0, pose = np.zeros(len(R.joints)), np.zeros(len(R.joints))
    q0[HIP], q0[KNEE] = 4 * step, -step  # left leg: the hip needs 4 cycles, the knee 1
    q0[R.joint_names.index("laj1")] = -8 * step  # left arm: 8 cycles, not the legs' business
    out = _move("harmonised", q0, pose)
    assert out[:, HIP] == pytest.approx([3 * step, 2 * step, step] + [0] * 9)
    assert out[:, KNEE] == pytest.approx([-0.75 * step, -0.5 * step, -0.25 * step] + [0] * 9)  # arrives with the hip
    arm = out[:, R.joint_names.index("laj1")]
    assert arm[7] == pytest.approx(0) and arm[6] == pytest.approx(-step)  # its own pace
    assert np.abs(np.diff(out, axis=0)).max() <= step + 1e-9  # never faster than the speed limit


def test_a_direct_move_sends_the_pose_at_once_and_bad_modes_are_refused():
    q0 = np.full(len(R.joints), 20.0)
    pose = np.zeros(len(R.joints))
    assert (_move("direct", q0, pose) == 0).all()
    with pytest.raises(ValueError, match="after_move='slow'"):
        _move("slow", q0, pose)


def test_fc_portugals_harmonised_pose_paces_every_joint_to_arrive_together():
    """FC Portugal's harmonize, hand-worked: what is left after the motion in flight, over the
    whole pose, in as many cycles as its largest part needs at 7.03 deg a cycle."""
    from nao_lab.behaviours.slots import PoseMove

    step = math.degrees(R.joints[0].max_speed) * 0.02
    pose, q = np.zeros(len(R.joints)), np.zeros(len(R.joints))
    pose[HIP], pose[KNEE] = 1.5 * step, -0.3 * step  # the hip needs 2 cycles: both go halfway
    m = PoseMove.for_robot(R, pose, 0.02, "fcp")
    out = m.targets(q)
    assert out[HIP] == pytest.approx(0.75 * step) and out[KNEE] == pytest.approx(-0.15 * step)
    flight = np.zeros(len(R.joints))
    flight[HIP] = 0.5 * step  # half a cycle's motion still to come: 1 step left, the pose itself
    assert m.targets(q, flight)[HIP] == pytest.approx(1.5 * step)
    flight[HIP] = -2.0 * step  # moving away: 3.5 steps left -> 4 cycles, the tracker asked for a quarter
    assert m.targets(q, flight)[HIP] == pytest.approx(-2.0 * step + 3.5 * step / 4)
