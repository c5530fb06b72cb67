"""The self-collision referee in both modes, and the freeze penalty in a running simulation."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.robot import build_robot
from nao_lab.robot.kinematics import body_poses
from nao_lab.sim.poses import named_joint_angles
from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings
from nao_lab.sim.referee import RefereeSettings, SelfCollisionReferee, penetration_depth, sat_depth
from nao_lab.sim.simulator import ServerSettings, Simulator

# Legs crossed through each other: hips rolled inward and yawed, knees bent (found by search;
# both the true penetration and the server's own 15-axis test flag it).
LEGS_CROSSED = dict(llj2=-21, rlj2=21, llj1=-60, rlj1=-47, llj3=-22, rlj3=-7, llj4=-24, rlj4=-42)
ROBOT = build_robot(0)
BOXES = tuple(b.name for b in ROBOT.bodies if b.collider and b.shape == "box")


def _pose(**deg):
    q = named_joint_angles(ROBOT, "zero")
    for name, value in deg.items():
        q[ROBOT.joint_names.index(name)] = np.radians(value)
    return q


def _fouls(q, mode):
    ref = SelfCollisionReferee(ROBOT, BOXES, RefereeSettings(
        mode=mode, tolerance=0.004 if mode == "penetration" else 0.04, penalty="record"))
    poses = body_poses(ROBOT, q)
    pos = np.array([poses[b][0] for b in BOXES])
    rot = np.array([poses[b][1] for b in BOXES])
    return [f.pair for f in ref.judge(0.02, pos, rot)]


@pytest.mark.parametrize("mode", ["penetration", "simspark"])
def test_crossed_legs_foul(mode):
    assert ("lshank", "rshank") in _fouls(_pose(**LEGS_CROSSED), mode)


@pytest.mark.parametrize("mode", ["penetration", "simspark"])
@pytest.mark.parametrize("pose", ["zero", "fcp_zero", "bent_knees", "squat"])
def test_ordinary_poses_do_not_foul(mode, pose):
    assert _fouls(named_joint_angles(ROBOT, pose), mode) == []


def test_resting_overlap_is_allowed_but_not_more():
    """Thigh and forearm overlap ~17 mm with the arms down: that is the pair's allowance."""
    ref = SelfCollisionReferee(ROBOT, BOXES, RefereeSettings())
    pair = ref.pair_names.index(("llowerarm", "lthigh"))
    assert ref.allowance[pair] == pytest.approx(0.017, abs=0.002)
    assert penetration_depth(ROBOT, named_joint_angles(ROBOT, "fcp_zero"), "llowerarm", "lthigh") == pytest.approx(0.017, abs=0.002)
    assert sum(a > 0 for a in ref.allowance) == 2  # only the two thigh-forearm pairs


def test_the_deepest_penetration_is_kept_as_the_foul_margin():
    """``deepest``: the episode's worst penetration beyond each pair's allowance; a foul is
    deepest > 4 mm, so a search can keep a margin to it. In the zero pose no boxes meet (nothing
    to report); FC Portugal's Zero sits at its allowance (0 beyond it); crossed legs go cm deep;
    a later, shallower cycle does not lower it."""
    ref = SelfCollisionReferee(ROBOT, BOXES, RefereeSettings(penalty="record"))

    def judge(q, t):
        poses = body_poses(ROBOT, q)
        ref.judge(t, np.array([poses[b][0] for b in BOXES]), np.array([poses[b][1] for b in BOXES]))

    judge(named_joint_angles(ROBOT, "zero"), 0.02)
    assert ref.deepest == -np.inf
    judge(named_joint_angles(ROBOT, "fcp_zero"), 0.03)
    assert ref.deepest == pytest.approx(0.0, abs=1e-9)  # thigh-forearm exactly at its allowance
    crossed = _pose(**LEGS_CROSSED)
    judge(crossed, 0.04)
    deep = penetration_depth(ROBOT, crossed, "lshank", "rshank")
    assert ref.deepest >= deep > 0.004
    judge(named_joint_angles(ROBOT, "zero"), 0.06)
    assert ref.deepest >= deep
    ref.reset()
    assert ref.deepest == -np.inf


def test_pure_roll_crossing_escapes_the_server_test():
    """The server's un-normalised edge axes vanish for parallel edges: a pure hip-roll crossing
    (legs overlapping by cm) is never flagged there, but it is a penetration foul."""
    q = _pose(llj2=-25, rlj2=25)
    assert penetration_depth(ROBOT, q, "lshank", "rshank") > 0.05
    assert _fouls(q, "simspark") == []
    assert ("lshank", "rshank") in _fouls(q, "penetration")


def test_sat_depth_hand_worked():
    """Two axis-aligned unit cubes 0.9 apart overlap by exactly 0.1; 1.2 apart are 0.2 apart."""
    eye = np.eye(3)[None]
    half = np.full((1, 3), 0.5)
    depth, hit = sat_depth(np.array([[0.9, 0, 0]]), eye, half, eye, half)
    assert depth[0] == pytest.approx(0.1) and hit[0]
    depth, hit = sat_depth(np.array([[1.2, 0, 0]]), eye, half, eye, half)
    assert depth[0] == pytest.approx(-0.2) and not hit[0]
    # server arithmetic: tolerance 0.04 tolerates a 0.03 overlap, not a 0.05 one
    _, hit = sat_depth(np.array([[0.97, 0, 0]]), eye, half, eye, half, tolerance=0.04, normalise=False)
    assert not hit[0]
    rot = np.array([[[np.cos(0.7), -np.sin(0.7), 0], [np.sin(0.7), np.cos(0.7), 0], [0, 0, 1]]])
    rot2 = np.array([[[1, 0, 0], [0, np.cos(0.9), -np.sin(0.9)], [0, np.sin(0.9), np.cos(0.9)]]])
    _, hit = sat_depth(np.array([[0.5, 0.1, 0]]), rot, half, rot2, half, tolerance=0.04, normalise=False)
    assert hit[0]


def test_settings_refuse_unknown_values():
    with pytest.raises(ValueError, match="referee.mode"):
        RefereeSettings(mode="gentle")
    with pytest.raises(ValueError, match="referee.penalty"):
        RefereeSettings(penalty="yellow_card")


def _crossing_run(penalty: str, seconds: float = 3.0):
    sim = Simulator(ROBOT, PybulletBackend(ROBOT, PybulletSettings()), RefereeSettings(penalty=penalty), ServerSettings())
    p = sim.reset("lying_face_up")
    target = np.radians(p.q)
    for name, deg in LEGS_CROSSED.items():
        target[ROBOT.joint_names.index(name)] = np.radians(deg)
    rows = []
    for _ in range(round(seconds / sim.cycle)):
        p = sim.step_targets(target)
        rows.append((p.time, p.q.copy(), p.frozen.copy(), len(p.fouls)))
    sim.close()
    return sim.referee, rows


def test_a_frozen_joint_holds_for_one_second_then_moves_again():
    referee, rows = _crossing_run("freeze")
    assert referee.fouls, "crossing the legs should foul"
    t_foul = referee.fouls[0].time
    knee = ROBOT.joint_names.index("llj4")
    frozen_rows = [r for r in rows if t_foul < r[0] <= t_foul + 1.0 - 1e-9]
    assert all(r[2][knee] for r in frozen_rows)
    assert all(r[2][ROBOT.joint_names.index("llj1")] for r in frozen_rows)  # the whole leg
    assert not any(r[2][ROBOT.joint_names.index("hj1")] for r in frozen_rows)  # the head has no checked box
    angles = np.array([r[1][knee] for r in frozen_rows[2:]])  # after the command in flight
    assert np.ptp(angles) < 2.0  # held (degrees)
    after = [r for r in rows if t_foul + 1.0 + 1e-9 < r[0] <= t_foul + 1.5]
    assert not after[0][2][knee]
    assert np.ptp([r[1][knee] for r in after]) > 5.0  # moves again towards its target
    # immune for 2 s after thawing: the legs stay crossed but are not frozen again before t+3 s
    assert not any(r[2][knee] for r in rows if t_foul + 1.0 + 1e-9 < r[0] < t_foul + 2.9)


def test_record_counts_without_freezing():
    referee, rows = _crossing_run("record", seconds=1.5)
    assert referee.fouls
    assert not any(r[2].any() for r in rows)


@pytest.mark.parametrize("mode", ["penetration", "simspark"])
def test_compiled_kernel_agrees_with_the_reference(mode):
    """The per-cycle kernel and the vectorised reference judge random poses alike."""
    ref = SelfCollisionReferee(ROBOT, BOXES, RefereeSettings(mode=mode, tolerance=0.004 if mode == "penetration" else 0.04))
    rng = np.random.default_rng(0)
    lo = np.array([j.lower for j in ROBOT.joints])
    hi = np.array([j.upper for j in ROBOT.joints])
    hits = 0
    for _ in range(300):
        poses = body_poses(ROBOT, rng.uniform(lo, hi))
        pos = np.array([poses[b][0] for b in BOXES])
        rot = np.array([poses[b][1] for b in BOXES])
        fast_depth, fast_hit = (x.copy() for x in ref._judge(pos, rot))
        excess = ref._excess
        slow_depth, slow_hit = ref._judge(pos, rot, all_pairs=True)
        assert np.array_equal(fast_hit, slow_hit)
        met = np.isfinite(fast_depth)
        assert fast_depth[met] == pytest.approx(slow_depth[met], abs=1e-12)
        assert np.all(slow_depth[~met] < 0)
        beyond = fast_depth[met] - ref.allowance[met]
        assert excess == (beyond.max() if met.any() else -np.inf)  # the foul margin, from the same loop
        hits += fast_hit.sum()
    assert hits > (10 if mode == "penetration" else 0)  # random poses do collide now and then
