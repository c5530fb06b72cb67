"""The task environments (``NaoLab/GetUp-v0``, ``NaoLab/Kick-v0``, ``NaoLab/TargetedKick-v0``): ``NaoEnv``
with a task's environment task, as a policy meets it."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from nao_lab.envs.nao_env import NaoEnv
from nao_lab.tasks.getup import GetUpEnvTask, GetUpSettings
from nao_lab.tasks.kick import KickEnvTask, KickName, KickSettings


def make_getup_env(task: GetUpSettings | None = None, reward=None, **kwargs: Any) -> NaoEnv:
    """The get-up for a policy (``GetUpEnvTask``): ``task`` a ``GetUpSettings`` (``fall="either"``:
    a side drawn per episode), ``reward`` a ``GetUpRewardSettings`` (None: eq. 5.7 at the end)."""
    settings = task or GetUpSettings()
    return NaoEnv(start_pose=settings.start_pose, task=GetUpEnvTask(settings, reward), **kwargs)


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
