"""The league server around the physics: delay, speed clamp, noise, blow-ups (start poses and
sensors, which depend on the engine, are in the backend suite, test_backends.py)."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.robot import build_robot
from nao_lab.sim.actuation import CommandDelay, TargetTracker
from nao_lab.sim.backend import RawState
from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator


def _sim(type_id=0, delay=1, physics=None, **server):
    r = build_robot(type_id)
    return Simulator(r, PybulletBackend(r, physics or PybulletSettings()), RefereeSettings(penalty="record"),
                     ServerSettings(action_delay=delay, **server))


def test_command_delay_realises_one_cycle_late_and_persists():
    d = CommandDelay(2, delay=1)
    assert d.push(np.array([1.0, 2.0])) == pytest.approx([0, 0])
    assert d.push(None) == pytest.approx([1, 2])  # realised now, then kept
    assert d.push(None) == pytest.approx([1, 2])
    assert CommandDelay(2, delay=0).push(np.array([3.0, 4.0])) == pytest.approx([3, 4])
    with pytest.raises(ValueError, match="action_delay"):
        CommandDelay(2, delay=-1)


def test_tracker_subtracts_the_command_in_flight_and_caps():
    track = TargetTracker(np.array([6.0, 6.0]), cycle=0.02)
    speeds = track(np.array([0.1, 10.0]), np.zeros(2), in_flight=np.array([2.0, 0.0]))
    assert speeds == pytest.approx([(0.1 - 0.04) / 0.02, 6.0])


@pytest.mark.parametrize("hold_gain", [0.0, 0.1], ids=["plain-motors", "creep-free-motors"])
def test_speed_is_clamped_to_the_joint_limit_and_the_delay_is_one_cycle(hold_gain):
    sim = _sim(physics=PybulletSettings(hold_gain=hold_gain))
    before = sim.reset("standing_zero").q
    idx = sim.robot.joint_names.index("laj1")  # shoulder pitch: moves freely standing
    cmd = np.zeros(len(sim.robot.joints))
    cmd[idx] = 20.0  # far above the 6.1395 rad/s cap
    q = [sim.step(cmd).q[idx] for _ in range(8)]
    sim.close()
    limit = np.degrees(6.1395)
    assert abs(q[0] - before[idx]) < 0.05  # first cycle: the command is still in flight
    assert abs(q[1] - q[0]) > 0.9 * limit * 0.02  # second: it acts
    speeds = np.diff(q) / 0.02  # deg/s
    # plain motors run at the cap; the creep-free ones track the cap's integral, catching up the
    # first cycle's start-up (a few percent over the cap at first, none on average)
    assert max(speeds) == pytest.approx(limit, rel=0.01 if hold_gain == 0 else 0.04)
    assert (q[-1] - q[1]) / (6 * 0.02) == pytest.approx(limit, rel=0.012)


def test_beam_noise_moves_the_start_and_is_seeded():
    sim = _sim(beam_noise_xy=0.05, beam_noise_angle=10.0)
    a = sim.reset("standing_zero", np.random.default_rng(1)).torso_pos.copy()
    b = sim.reset("standing_zero", np.random.default_rng(1)).torso_pos.copy()
    c = sim.reset("standing_zero", np.random.default_rng(2)).torso_pos.copy()
    sim.close()
    assert np.array_equal(a, b)
    assert np.linalg.norm(a[:2] - c[:2]) > 1e-4


def test_noise_is_off_by_default_and_on_when_asked():
    sim = _sim()
    p1 = sim.reset("standing_zero", np.random.default_rng(0))
    noisy = _sim(noise_joint=1.0)
    p2 = noisy.reset("standing_zero", np.random.default_rng(0))
    sim.close(), noisy.close()
    assert np.abs(p1.q).max() < 0.5
    assert np.abs(p2.q - p1.q).max() > 0.5


def test_blown_up_state_is_reported_not_raised():
    sim = _sim()
    p = sim.reset("standing_zero")
    bad = RawState(**{**p.raw.__dict__, "q": np.full_like(p.raw.q, np.nan)})
    assert sim._perceive(bad, [], None).sim_failed
    fast = RawState(**{**p.raw.__dict__, "max_link_speed": 80.0})
    assert sim._perceive(fast, [], None).sim_failed
    sim.close()


def test_unknown_start_pose_is_refused():
    sim = _sim()
    with pytest.raises(ValueError, match="unknown start pose"):
        sim.reset("handstand")
    sim.close()
