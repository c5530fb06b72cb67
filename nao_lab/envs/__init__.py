"""Gymnasium environments: ``NaoLab/Nao-v0`` and the tasks' (registered by ``import nao_lab``)."""

from nao_lab.envs.registration import ENV_ID, ENV_IDS, register_envs

__all__ = ["ENV_ID", "ENV_IDS", "NaoEnv", "register_envs"]


def __getattr__(name: str):
    if name == "NaoEnv":  # imported on use, so registering the ids imports no simulator
        from nao_lab.envs.nao_env import NaoEnv

        return NaoEnv
    raise AttributeError(name)
