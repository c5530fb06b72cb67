"""The league 2026 robots as a Gymnasium environment: it passes Gymnasium's checker, its starts
are what they say (standing, on the back, on the front, noisy by the seed), and one episode's
observations are the same numbers on the lean world, rcsssmj's loop and the real server."""

from __future__ import annotations

import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from nao_lab.envs.league_env import LeagueEnv, StartNoise
from tests.conftest import needs_league_server

pytestmark = needs_league_server


def test_the_environment_passes_gymnasiums_checker():
    env = LeagueEnv("T1", settle=0.1)
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


@pytest.mark.parametrize("start", ["standing", "back", "front"])
def test_a_start_is_the_pose_it_names_and_its_noise_follows_the_seed(start):
    env = LeagueEnv("T1", start=start, settle=1.0)
    try:
        obs, info = env.reset(seed=3)
        again, _ = env.reset(seed=3)
        other, _ = env.reset(seed=4)
    finally:
        env.close()
    n = len(env.robot.joints)
    w, x, y, z = obs[2 * n + 6:2 * n + 10]
    chest_up = 2 * (x * z - w * y)  # the torso's x axis (its chest), world z
    height = obs[-1]
    if start == "standing":
        assert height > 0.6 and info["torso_height"] == pytest.approx(height, abs=1e-6)
    else:
        assert height < 0.2 and (chest_up > 0.9 if start == "back" else chest_up < -0.9)
    assert np.array_equal(obs, again) and not np.array_equal(obs, other)


def _episode(world: str) -> np.ndarray:
    env = LeagueEnv("T1", start="standing", world=world, settle=0.4, start_noise=StartNoise(0.0, 0.0))
    try:
        seen = [env.reset(seed=0)[0]]
        knee = env.robot.joints.index(env.robot.joint("rlj4"))
        for cycle in range(60):
            action = np.zeros(len(env.robot.joints))
            action[knee] = 40 * math.sin(cycle / 6) ** 2  # the right knee bent and stretched
            seen.append(env.step(action)[0])
    finally:
        env.close()
    return np.array(seen)


def test_an_episode_is_the_same_numbers_on_every_league_world():
    lean = _episode("lean")
    assert np.ptp(lean[:, 20]) > 20  # the right knee moved (q_rlj4 is the 21st joint)
    for world in ("in_process", "server"):
        assert np.array_equal(_episode(world), lean), world


def test_gymnasium_makes_the_t1_and_the_k1_by_their_ids():
    import gymnasium as gym

    import nao_lab  # noqa: F401  (registers the ids)

    for robot, hinges in (("T1", 23), ("K1", 22)):
        env = gym.make(f"NaoLab/{robot}-v0", start="back", settle=0.2)
        try:
            obs, _ = env.reset(seed=0)
            assert env.unwrapped.robot.name == robot and env.action_space.shape == (hinges,)
            assert obs.shape == (2 * hinges + 11,) and obs[-1] < 0.2  # on its back
        finally:
            env.close()


def test_mistakes_are_refused():
    with pytest.raises(ValueError, match="start="):
        LeagueEnv("T1", start="sitting")
    with pytest.raises(ValueError, match="world="):
        LeagueEnv("T1", world="moon")
    env = LeagueEnv("T1", settle=0.0)
    try:
        env.reset(seed=0)
        with pytest.raises(ValueError, match="finite joint targets"):
            env.step(np.full(len(env.robot.joints), np.nan))
    finally:
        env.close()
