"""The league 2026 robots as Gymnasium environments: ``NaoEnv`` on the league's engine passes
Gymnasium's checker, its starts are what they say (standing, on the back, on the front, noisy by
the seed, repeated by it), and one episode is the same numbers on the lean world, rcsssmj's loop
and the real server, to the sensors' rounding."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import nao_lab  # noqa: F401  (registers the ids)
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.sim.league_settings import LeagueWorldSettings
from nao_lab.sim.simulator import ServerSettings
from tests.conftest import needs_league_server

pytestmark = needs_league_server
NOISY = ServerSettings(beam_noise_xy=0.01, beam_noise_angle=2.0, noise_joint=0.2)


def test_the_environment_passes_gymnasiums_checker():
    env = gym.make("NaoLab/T1-v0", sim=LeagueWorldSettings(settle=0.1))
    try:
        check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


@pytest.mark.parametrize("start", ["standing_bent_knees", "fall_back", "fall_forward"])
def test_a_start_is_the_pose_it_names_and_its_noise_follows_the_seed(start):
    env = NaoEnv("T1", sim=LeagueWorldSettings(), server=NOISY, start_pose=start)
    try:
        obs, info = env.reset(seed=3)
        chest_up = env.sim.last.torso_rot[2, 0]  # the torso's x axis (its chest), world z
        again, _ = env.reset(seed=3)
        other, _ = env.reset(seed=4)
    finally:
        env.close()
    if start == "standing_bent_knees":
        assert info["head_height"] > 1.0
    else:
        assert info["head_height"] < 0.3 and (chest_up > 0.9 if start == "fall_back" else chest_up < -0.9)
    assert np.array_equal(obs, again) and not np.array_equal(obs, other)


def _episode(world: str) -> np.ndarray:
    env = NaoEnv("T1", sim=LeagueWorldSettings(world=world, settle=0.4), start_pose="standing_bent_knees")
    try:
        seen = [env.reset(seed=0)[0]]
        knee = env.action_joints.index("rlj4")
        for cycle in range(60):
            action = env.commanded.copy()
            action[knee] = 40 * math.sin(cycle / 6) ** 2  # the right knee bent and stretched
            seen.append(env.step(action)[0])
    finally:
        env.close()
    return np.array(seen)


def test_an_episode_is_the_same_numbers_on_every_league_world():
    lean = _episode("lean")
    knee = NaoEnv("T1", sim=LeagueWorldSettings()).robot.joint_names.index("rlj4")
    assert np.ptp(lean[:, knee]) > 20  # the right knee moved
    for world in ("in_process", "server"):
        # one rounding step (0.01 deg, 0.01 deg/s): the server's world ran on before this episode
        assert np.abs(_episode(world) - lean).max() <= 0.0101, world


def test_gymnasium_makes_the_t1_and_the_k1_by_their_ids():
    for robot, hinges in (("T1", 23), ("K1", 22)):
        env = gym.make(f"NaoLab/{robot}-v0", start_pose="fall_back", sim=LeagueWorldSettings(settle=0.2))
        try:
            obs, info = env.reset(seed=0)
            assert env.unwrapped.robot.name == robot and env.action_space.shape == (hinges - 2,)  # the head held
            assert obs.shape == (hinges + 6,) and info["head_height"] < 0.3  # on its back
        finally:
            env.close()


def test_mistakes_are_one_line():
    from nao_lab.errors import NaoLabError

    with pytest.raises(ValueError, match="T1 cannot start from sitting"):
        NaoEnv("T1", sim=LeagueWorldSettings(), start_pose="sitting")
    with pytest.raises(ValueError, match="sim.world='moon'"):
        LeagueWorldSettings(world="moon")
    with pytest.raises(NaoLabError, match="takes joint targets"):
        NaoEnv("T1", sim=LeagueWorldSettings(), action_mode="speeds").step(np.zeros(23))
    env = NaoEnv("T1", sim=LeagueWorldSettings(settle=0.0))
    try:
        env.reset(seed=0)
        with pytest.raises(ValueError, match="must be finite"):
            env.step(np.full(env.action_space.shape, np.nan))
    finally:
        env.close()
