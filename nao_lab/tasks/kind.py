"""What a task is to the rest of nao-lab: one ``TaskKind`` per task, made by its module, so that
the optimisers, evaluators, modes, plots and summaries reach every task the same way and name
none of them."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable


@dataclass(frozen=True)
class Figure:
    """One of a task's figures over trials, as a table shows it: ``value * scale`` in ``fmt``."""

    key: str  # its key in the figures (summary.json, evaluation.json)
    label: str  # a column's heading
    scale: float = 1.0
    fmt: str = "{:.2f}"
    higher_is_better: bool = True


@dataclass(frozen=True)
class TaskKind:
    """A task: its settings and rewards, its two episodes (a slot behaviour's, a policy's
    environment), its outcomes and its figures.

    ``slot_task(env, settings, reward)`` runs a slot behaviour's episodes in a ``NaoEnv``;
    ``env_task(settings, reward)`` is the episode as a ``NaoEnv`` task, for a policy;
    ``check(settings, reward, robot, neural)`` refuses what cannot run (a ``ValueError``);
    ``failed()`` is the outcome of a trial that could not be run; ``summarise(outcomes)`` the
    figures over trials; ``describe(figures)`` one log line of them; ``plot(out, outcomes, title)``
    an evaluation's distribution."""

    name: str  # task.name
    title: str  # what the skill is called in sentences ("get-up")
    settings: type  # the task group's schema
    reward: type  # the reward group's schema
    headline: str  # the figure a mode returns (a sweep's objective of mode=evaluate)
    table: tuple[Figure, ...]  # the figures a grid's table reports
    score_label: str  # what an outcome's ``score`` is (a learning curve's axis)
    slot_task: Callable[..., Any]
    env_task: Callable[..., Any]
    check: Callable[..., None]
    failed: Callable[[], Any]
    summarise: Callable[[list], dict]
    describe: Callable[[dict], str]
    plot: Callable[..., Any]
    success_first: bool = True  # a learning curve shows the success rate (else the score, until a success)
    plays: tuple[str, ...] = ("slots", "neural")  # the behaviour kinds its episodes play (behaviour.name)


@dataclass(frozen=True)
class Motion:
    """A slot behaviour about to be played, as its episode needs to know it (``reset``'s
    ``options["motion"]``): a policy's episode has none."""

    cycles: int  # cycles its slots last (the head heights the rewards see are theirs)
    duration: float  # s: a trial that does not stand is scored as standing this late
    slots: int = 0  # how many slots it has (a kick's s_b)
