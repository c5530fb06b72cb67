"""The entry points of the Gymnasium ids (``nao_lab.envs.registration``): ``gymnasium.make(id,
sim="pybullet_fast")`` names a preset of ``conf/`` (or passes a settings object) for ``sim``,
``referee`` and ``server``; the environments themselves take settings objects only (None: the
classes' defaults, which are those of ``conf/``'s default presets)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from nao_lab import tasks
from nao_lab.config import preset
from nao_lab.envs.nao_env import NaoEnv



def _settings(kwargs: dict) -> dict:
    for group in ("sim", "referee", "server"):
        if isinstance(kwargs.get(group), str):
            kwargs[group] = preset(group, kwargs[group])
    return kwargs


def nao(**kwargs: Any) -> NaoEnv:
    """``NaoLab/Nao-v0``: the robot alone."""
    return NaoEnv(**_settings(kwargs))


def league(robot: str = "T1", sim: Any = "league_mujoco", start_pose: str = "standing_bent_knees",
           **kwargs: Any) -> NaoEnv:
    """``NaoLab/T1-v0``, ``NaoLab/K1-v0``: a league 2026 robot alone on the league's engine
    (``sim="league"``: on a real rcssservermj), standing in its ready stance (``start_pose``:
    ``fall_back``, ``fall_forward`` lying as a get-up starts)."""
    return NaoEnv(robot=robot, **_settings(dict(kwargs, sim=sim, start_pose=start_pose)))


def getup(task=None, **kwargs: Any) -> NaoEnv:
    """``NaoLab/GetUp-v0``: ``task`` a ``GetUpSettings`` (``fall="either"``: a side drawn per
    episode), ``reward`` a ``GetUpRewardSettings`` (None: eq. 5.7 at the end)."""
    return tasks.make_env(task, name="getup", **_settings(kwargs))


def kick(task=None, **kwargs: Any) -> NaoEnv:
    """``NaoLab/Kick-v0``: ``task`` a ``KickSettings``, ``reward`` a ``KickRewardSettings`` (None: eq. 6.4)."""
    return tasks.make_env(task and replace(task, name="kick"), name="kick", **_settings(kwargs))


def targeted_kick(task=None, **kwargs: Any) -> NaoEnv:
    """``NaoLab/TargetedKick-v0``: the kick scene with a target per episode."""
    return tasks.make_env(task and replace(task, name="targeted_kick"), name="targeted_kick", **_settings(kwargs))
