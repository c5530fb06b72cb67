"""The tasks: what an episode is and how it is scored. One module per task; this registry is
how the rest of nao-lab (evaluators, the CLI) reaches them without knowing which it has.

A task module provides a frozen ``Settings`` dataclass (with ``start_pose`` and ``ball``), a
task class built from an environment and those settings whose ``run(behaviour, seed)``
returns a plain outcome record (``fitness``, ``success``, ``fouls``, ``sim_failed``), a
``failed`` outcome for a trial whose worker kept crashing, and ``summarise(outcomes)``, the
task's figures over many trials as a plain dict.
"""

from __future__ import annotations

import math

from nao_lab.tasks import getup, kick

TASKS = ("getup", "kick", "targeted_kick")


def make_task(env, settings, reward=None):
    """The task object that runs ``settings``' episodes in ``env``, scored by ``reward``."""
    if isinstance(settings, getup.GetUpSettings):
        return getup.GetUpTask(env, settings, reward)
    return kick.KickTask(env, settings, reward)


def check(settings, reward, robot, neural: bool = False) -> None:
    """Refuse, in one line and before any world is built, a reward of another task (or of the
    other path: ``neural`` is a policy's episodes) or a kick scene that cannot be set up."""
    if isinstance(settings, getup.GetUpSettings):
        getup.check_reward(reward, neural)
        getup.check_settings(settings, neural)
    else:
        kick.check_reward(settings, reward, neural)
        kick.check_placement(robot, settings)


def failed_outcome(settings):
    """The outcome of a trial that could not be run (NaN fitness, ``sim_failed``)."""
    nan = math.nan
    if isinstance(settings, getup.GetUpSettings):
        return getup.GetUpOutcome(nan, nan, False, nan, nan, 0, 0.0, 0, True)
    return kick.KickOutcome(nan, nan, nan, nan, 0, False, 0, 0, True)


def summarise(settings, outcomes: list) -> dict:
    """The task's figures over ``outcomes`` (plain numbers, for summary.json and evaluation.json)."""
    if isinstance(settings, getup.GetUpSettings):
        return getup.summarise(outcomes)
    return kick.summarise(outcomes)


def needs_ball(settings) -> bool:
    return bool(getattr(settings, "ball", False))
