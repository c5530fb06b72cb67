"""Gymnasium environments; importing this registers ``NaoLab/Nao-v0``."""

import gymnasium as gym

from nao_lab.envs.nao_env import NaoEnv

ENV_ID = "NaoLab/Nao-v0"
if ENV_ID not in gym.registry:
    # 500 cycles = 10 s at the league's 50 Hz.
    gym.register(id=ENV_ID, entry_point="nao_lab.envs.nao_env:NaoEnv", max_episode_steps=500)

__all__ = ["ENV_ID", "NaoEnv"]
