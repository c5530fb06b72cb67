"""Behaviour cloning before PPO (``optimiser.teachers``): a policy's warm start from slot behaviours.

PPO from a random policy never found a stand (experiments/ppo/README.md). Here the policy first
imitates slot get-ups that do stand (one per side, each file's recorded ``task.fall`` choosing
its side), in the training world and with its observations: ``demonstrate`` plays each teacher
through the policy's own environment (the slot task's targets, cycle by cycle: the behaviour,
then the move to its after-pose), with ``teacher_noise`` added to what is executed but not to
the label, so the states around the teacher's path are seen too. ``clone`` fits the actor's
deterministic action to the labels and the critic to the demonstrations' discounted returns
(the environment's own reward), once the normaliser has taken in their observations. Optional
DAgger rounds (``imitation_rounds``) play the clone itself and label the states it reaches with
the teacher's targets of the same cycle. PPO then starts from the clone.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.neural import ActionMap
from nao_lab.behaviours.reference import SlotTeacher
from nao_lab.errors import NaoLabError
from nao_lab.paths import project_path
from nao_lab.tasks import policy_env
from nao_lab.tasks.getup import Fall, GetUpSettings

log = logging.getLogger("nao_lab")


@dataclass
class Teacher:
    path: str
    fall: Fall
    player: SlotTeacher
    text: str  # the file's text: a residual policy's file carries its references (PolicyShape.references)


def load_teachers(paths, task: GetUpSettings, robot) -> list[Teacher]:
    """The teachers of ``optimiser.teachers``, each with the side it gets up from; one line for a
    missing file, a kick's teacher, or a side the task's falls do not include."""
    if paths and not isinstance(task, GetUpSettings):
        raise NaoLabError("optimiser.teachers: slot get-ups only (a kick's slot episode has a stance and a ball "
                          "to place, not yet played as a policy's teacher)")
    teachers = []
    sides = {Fall.back, Fall.front} if task.fall == Fall.either else {task.fall}

    for path in paths:
        p = project_path(path)
        if not Path(p).is_file():
            raise NaoLabError(f"optimiser.teachers: no such file {path}")
        text = xml_io.read(p)  # read once: the teacher and the policy file's copy are the same text
        teacher = SlotTeacher.from_xml(text, robot, str(path))
        fall = Fall((teacher.behaviour.recorded or {}).get("task.fall", "back"))
        if fall not in sides:
            raise NaoLabError(f"optimiser.teachers: {path} gets up from the {fall.value}; this task falls "
                              f"{task.fall.value}")
        teachers.append(Teacher(str(path), fall, teacher, text))
    return teachers


def references(teachers: list[Teacher], task: GetUpSettings) -> tuple[tuple[str, str], ...]:
    """A residual policy's reference motions (side, file text), one per side the task falls to;
    one line when a side has none or two."""
    sides = [Fall.back, Fall.front] if task.fall == Fall.either else [task.fall]
    refs = []
    for side in sides:
        mine = [t for t in teachers if t.fall == side]
        if len(mine) != 1:
            raise NaoLabError(f"optimiser.action_mode=residual: optimiser.teachers needs exactly one get-up from the "
                              f"{side.value} (the reference a residual policy corrects); it has {len(mine)}")
        refs.append((side.value, mine[0].text))
    return tuple(refs)


@dataclass
class Demonstrations:
    """Per cycle: the observation, the teacher's action in [-1, 1], the discounted return to go."""

    obs: np.ndarray
    actions: np.ndarray
    returns: np.ndarray
    episodes: int
    stood: int  # episodes that ended standing

    def join(self, other: "Demonstrations") -> "Demonstrations":
        return Demonstrations(np.concatenate([self.obs, other.obs]), np.concatenate([self.actions, other.actions]),
                              np.concatenate([self.returns, other.returns]), self.episodes + other.episodes,
                              self.stood + other.stood)


def demonstrate(spec, observe_action: bool, shape, teachers: list[Teacher], episodes: int, seed: int, gamma: float,
                noise: float, student=None) -> Demonstrations:
    """``episodes`` episodes per teacher in ``spec``'s policy world, each from the teacher's side.
    Executed: the teacher's action plus Gaussian ``noise`` (in action units), or the ``student``'s
    (a ``NeuralBehaviour``: DAgger); labelled: the action (``shape``'s mapping) that sends the
    teacher's target of that cycle."""
    obs_all, act_all, ret_all = [], [], []
    n_eps = stood = 0
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0x1417]))
    for t in teachers:
        env = policy_env(replace(spec, task=replace(spec.task, fall=t.fall)), observe_action)
        actions = ActionMap(shape, env)
        try:
            for _ in range(episodes):
                obs, _ = env.reset(seed=int(rng.integers(2 ** 31)))
                t.player.start(env)
                actions.start()
                rewards = []
                while True:
                    label = actions.action_of(t.player.targets(env))
                    obs_all.append(obs)
                    act_all.append(label)
                    act = student.act(obs) if student is not None else label + noise * rng.standard_normal(len(label))
                    obs, r, terminated, truncated, _ = env.step(actions.targets(act))
                    rewards.append(r)
                    if terminated or truncated:
                        break
                g, rtg = 0.0, []
                for r in reversed(rewards):
                    g = r + gamma * g
                    rtg.append(g)
                ret_all.extend(reversed(rtg))
                n_eps += 1
                stood += bool(env.task.outcome.success)
        finally:
            env.close()
    return Demonstrations(np.asarray(obs_all, np.float32), np.asarray(act_all, np.float32),
                          np.asarray(ret_all, np.float32), n_eps, stood)


def clone(actor_body, critic_body, squash: bool, demos: Demonstrations, epochs: int, lr: float,
          minibatch: int, generator) -> list[dict]:
    """Fit the actor's deterministic action (tanh of its location when ``squash``) to the
    demonstrations' actions and the critic to their returns (mean squared errors, Adam; the
    bodies' normaliser has taken the observations in). A row per epoch."""
    import torch

    obs = torch.as_tensor(demos.obs)
    act = torch.as_tensor(demos.actions)
    ret = torch.as_tensor(demos.returns).unsqueeze(-1)
    params = [p for p in actor_body.parameters() if p.requires_grad] + \
             [p for m in critic_body[1:] for p in m.parameters()]  # the critic's normaliser is the actor's
    optim = torch.optim.Adam(params, lr=lr)
    scale = float(ret.std()) + 1e-6  # the value loss in the returns' own units, beside the action's
    rows = []
    for epoch in range(1, epochs + 1):
        perm = torch.randperm(len(obs), generator=generator)
        sums = np.zeros(2)
        for idx in perm.split(minibatch):
            loc = actor_body(obs[idx])
            a = torch.tanh(loc) if squash else loc
            actor_loss = torch.mean((a - act[idx]) ** 2)
            critic_loss = torch.mean(((critic_body(obs[idx]) - ret[idx]) / scale) ** 2)
            optim.zero_grad()
            (actor_loss + critic_loss).backward()
            optim.step()
            sums += [float(actor_loss.detach()) * len(idx), float(critic_loss.detach()) * len(idx)]
        rows.append({"epoch": epoch, "samples": len(obs), "actor_mse": sums[0] / len(obs),
                     "critic_mse": sums[1] / len(obs)})
    return rows
