"""The tasks: what an episode is and how it is scored. One module per task, each making its
``TaskKind`` (``nao_lab.tasks.kind``); this registry is how the rest of nao-lab (evaluators,
optimisers, modes, plots, summaries) reaches them without knowing which it has.

A task module provides a frozen settings dataclass (with ``name``, ``start_pose``, ``ball`` and
``timeout``), a slot task built from an environment and those settings whose ``run(behaviour,
seed)`` returns a plain outcome record (``fitness``, ``success``, ``score``, ``fouls``,
``sim_failed``), the same episode as an environment task for a policy, and its figures.
"""

from __future__ import annotations

from typing import Any

from nao_lab.behaviours.neural import ActionMap, NeuralBehaviour, PolicyShape
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.errors import NaoLabError
from nao_lab.robot.facts import CYCLE
from nao_lab.robot import robot_of
from nao_lab.tasks import getup, kick, walk
from nao_lab.tasks.kind import Figure, TaskKind

TASKS: dict[str, TaskKind] = {k.name: k for k in (getup.TASK, kick.KICK, kick.TARGETED, walk.TASK)}

__all__ = ["Figure", "PolicyRunner", "TASKS", "TaskKind", "check_plays", "kind", "register"]


def register(k: TaskKind) -> TaskKind:
    """Add a task of another module (its ``TaskKind``): ``task=<name>`` and every path reach it. A
    task's conf file names its module (``task.module``), which registers itself when imported."""
    TASKS[k.name] = k
    return k


def kind(task) -> TaskKind:
    """The kind of ``task`` (its settings, or its name)."""
    name = str(task if isinstance(task, str) else task.name)
    if name not in TASKS:
        raise ValueError(f"task.name={name!r} is not a task: choose one of {', '.join(TASKS)}")
    return TASKS[name]




def check(settings, reward, robot, neural: bool = False) -> None:
    """Refuse, in one line and before any world is built, a reward of another task (or of the
    other path: ``neural`` is a policy's episodes) or a scene that cannot be set up."""
    kind(settings).check(settings, reward, robot, neural)


def check_plays(task_name: str, behaviour_name: str) -> None:
    """Refuse, in one line, a behaviour kind the task does not play (a gait's get-up, a walk's slots)."""
    k = kind(task_name)
    if behaviour_name not in k.plays:
        raise NaoLabError(f"task={k.name} plays behaviour={' or behaviour='.join(k.plays)}, not behaviour={behaviour_name}")


def failed_outcome(settings):
    """The outcome of a trial that could not be run (NaN fitness, ``sim_failed``)."""
    return kind(settings).failed()


def summarise(settings, outcomes: list) -> dict:
    """The task's figures over ``outcomes`` (plain numbers, for summary.json and evaluation.json)."""
    return kind(settings).summarise(outcomes)


def describe(settings, figures: dict) -> str:
    """One log line of the task's figures."""
    if not figures.get("trials"):
        return f"no fresh trial judged it ({figures.get('unjudged', 'no trial')})"
    return kind(settings).describe(figures)


def make_env(task=None, reward=None, name: str = "getup", truncate: bool = True, **kwargs: Any) -> NaoEnv:
    """The task's episode in a ``NaoEnv`` (``task``: its settings, or the defaults of ``name``),
    truncated at the task's ``timeout`` (``truncate``; ``max_cycles`` may say otherwise: a slot
    behaviour's episode ends itself); the rest as ``NaoEnv``'s."""
    k = kind(task if task is not None else name)
    task = task if task is not None else k.settings(name=k.name)
    if truncate and kwargs.get("max_cycles") is None:
        kwargs["max_cycles"] = max(1, round(task.timeout / getattr(kwargs.get("sim"), "cycle", CYCLE)))
    return NaoEnv(start_pose=task.start_pose, ball=task.ball, task=k.env_task(task, reward), **kwargs)


def slot_env(spec) -> NaoEnv:
    """The environment a slot behaviour is played in for ``spec`` (a world spec): the task's
    episode, every joint driven (head included), ending itself. What a slot behaviour cannot play
    (a per-step reward, a side drawn per episode) is a ``ValueError``."""
    robot = robot_of(spec.robot_type)
    check(spec.task, spec.reward, robot)
    return make_env(spec.task, reward=spec.reward, robot=robot, sim=spec.sim,
                    referee=spec.referee, server=spec.server, action_mode="targets_all", truncate=False)


def slot_task(spec):
    """What plays slot behaviours' trials for ``spec``: ``run(behaviour, seed[, target])`` -> outcome."""
    return kind(spec.task).slot_task(slot_env(spec))


def policy_env(spec, observe_action: bool = False) -> NaoEnv:
    """The environment a policy acts in for ``spec`` (a world spec: robot type, engine, referee,
    server, task, reward): the task's episode, truncated at its timeout. What a policy cannot play
    (a reward that gates on slots) is a ``ValueError``."""
    robot = robot_of(spec.robot_type)
    check(spec.task, spec.reward, robot, neural=True)
    return make_env(spec.task, reward=spec.reward, robot=robot, sim=spec.sim,
                    referee=spec.referee, server=spec.server, action_mode="targets", observe_action=observe_action)


class PolicyRunner:
    """Plays a policy's episodes in one environment; ``run`` returns the task's outcome record,
    as a slot task's ``run`` does (so the evaluators play either kind)."""

    def __init__(self, env) -> None:
        self.env = env
        self._maps: dict[PolicyShape, ActionMap] = {}  # per policy shape played: its references built once

    def run(self, behaviour: NeuralBehaviour, seed: int, target: tuple[float, float] | None = None):
        env = self.env
        obs, _ = env.reset(seed=seed, options={"target": target} if target is not None else None)
        actions = self._maps.get(behaviour.shape)
        if actions is None:
            actions = self._maps[behaviour.shape] = ActionMap(behaviour.shape, env)
        actions.start()
        while True:
            obs, _, terminated, truncated, _ = env.step(actions.targets(behaviour.act(obs)))
            if terminated or truncated:
                return env.task.outcome
