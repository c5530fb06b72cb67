"""The task environments (``NaoLab/Kick-v0``, ``NaoLab/TargetedKick-v0``): ``NaoEnv`` with a task."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from nao_lab.envs.nao_env import NaoEnv
from nao_lab.tasks.kick import KickEnvTask, KickName, KickSettings


def _kick_env(name: KickName, task: KickSettings | None, reward=None, **kwargs: Any) -> NaoEnv:
    settings = replace(task or KickSettings(), name=name)
    return NaoEnv(start_pose=settings.start_pose, ball=True, task=KickEnvTask(settings, reward), **kwargs)


def make_kick_env(task: KickSettings | None = None, **kwargs: Any) -> NaoEnv:
    """The kick scene for a policy (``KickEnvTask``): ``task`` a ``KickSettings``, ``reward`` a
    ``KickRewardSettings`` (None: eq. 6.4), the rest ``NaoEnv``'s."""
    return _kick_env(KickName.kick, task, **kwargs)


def make_targeted_kick_env(task: KickSettings | None = None, **kwargs: Any) -> NaoEnv:
    """The targeted kick scene for a policy: a target per episode."""
    return _kick_env(KickName.targeted_kick, task, **kwargs)
