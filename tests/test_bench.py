"""The bench's workloads measure what they claim: every joint moves, nothing fouls, nobody falls."""

import numpy as np
import pytest

from nao_lab import bench


@pytest.mark.parametrize("preset", ["pybullet_fast", "mujoco"])
def test_sine_workload_moves_every_joint_without_fouls_or_falls(preset):
    settings = bench.preset("sim", preset)
    env, actions = bench._env_and_actions(settings, "sine", 400)
    env.reset(seed=0)
    swing = np.ptp(np.array(actions), axis=0)
    assert (swing > 2 * bench.SINE_AMPLITUDE * 0.9).all()  # every controlled joint swings ~ +-6 deg
    lowest = 1.0
    for a in actions:
        _, _, terminated, _, info = env.step(a)
        lowest = min(lowest, info["head_height"])
        assert not terminated
    assert env.sim.referee.colliding_cycles == 0
    assert lowest > 0.45
    env.close()
