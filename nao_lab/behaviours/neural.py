"""Neural behaviours: a policy network from observation to joint targets, and what plays it.

A policy file (``policy.pt``, written by ``optimiser=ppo``; its checkpoints hold the same) is a
plain dict saved by ``torch.save``: the network's shape (``PolicyShape``), its weights with the
observation normaliser's statistics, and the config of the run that made it (robot, engine,
server, task, reward), so that ``mode=evaluate behaviour=neural behaviour.checkpoint=<file>``
plays it in the world it was trained in. The policy's actions are in [-1, 1], mapped linearly
onto the controlled joints' league ranges (``to_targets``); played, it acts deterministically
(the distribution's mode).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any, Optional

import numpy as np

from nao_lab.errors import NaoLabError
from nao_lab.settings import coerce_fields

POLICY_FORMAT = 1  # the policy file's layout; a newer one is refused in one line


@dataclass(frozen=True)
class NeuralBehaviourSettings:
    """``behaviour=neural``: the policy file mode=evaluate and mode=replay play."""

    name: str = "neural"
    checkpoint: Optional[str] = None  # a policy.pt or checkpoint.pt of an optimiser=ppo run


class Activation(StrEnum):
    tanh = "tanh"
    relu = "relu"
    elu = "elu"


class Distribution(StrEnum):
    tanh_normal = "tanh_normal"  # a Normal squashed by tanh into [-1, 1]
    clipped_normal = "clipped_normal"  # a Normal whose samples are clipped to [-1, 1] by the environment


@dataclass(frozen=True)
class PolicyShape:
    """What builds the networks again: sizes, activation, distribution."""

    observations: int
    actions: int
    hidden: tuple[int, ...] = (64, 64)
    activation: Activation = Activation.tanh
    distribution: Distribution = Distribution.tanh_normal
    init_log_std: float = -0.5
    obs_clip: float = 10.0

    def __post_init__(self) -> None:
        coerce_fields(self, "optimiser")


def to_targets(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """A policy's action in [-1, 1] (clipped) -> joint targets within [low, high] (the league ranges)."""
    a = np.clip(np.asarray(action, float), -1.0, 1.0)
    return low + (a + 1.0) * 0.5 * (high - low)


def _torch():
    import torch

    return torch


def make_networks(shape: PolicyShape):
    """(normaliser, actor body, critic body): ``nao_lab.behaviours.networks`` (torch is imported
    only where a network is built)."""
    from nao_lab.behaviours.networks import make_networks as build

    return build(shape)


@dataclass
class NeuralBehaviour:
    """A trained policy, played deterministically: observation -> joint targets (deg).

    Picklable as plain arrays, so evaluator workers receive it as they receive a slot behaviour;
    each builds its network once (``act``)."""

    shape: PolicyShape
    weights: dict[str, np.ndarray]  # the actor's state (normaliser included)
    config: str  # the config (YAML) of the run that made it
    observe_action: bool = False
    source: str = ""
    _net: Any = None

    @property
    def duration(self) -> float:  # what a slot behaviour reports; a policy runs until the episode ends
        return float("nan")

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_net"] = None
        return state

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The deterministic action in [-1, 1]: the distribution's location, squashed as sampled."""
        torch = _torch()
        if self._net is None:
            _, actor, _ = make_networks(self.shape)
            actor.load_state_dict({k: torch.as_tensor(v) for k, v in self.weights.items()})
            actor.eval()
            self._net = actor
        with torch.no_grad():
            loc = self._net(torch.as_tensor(obs, dtype=torch.float32)).numpy()
        return np.tanh(loc) if self.shape.distribution == Distribution.tanh_normal else np.clip(loc, -1.0, 1.0)

    @staticmethod
    def load(path: str | Path) -> "NeuralBehaviour":
        """A policy file (or a checkpoint holding one); a missing or malformed one is one line."""
        torch = _torch()
        p = Path(path)
        if not p.is_file():
            raise NaoLabError(f"behaviour.checkpoint={path}: no such file (a policy.pt or checkpoint.pt of an "
                              "optimiser=ppo run)")
        try:
            data = torch.load(p, map_location="cpu", weights_only=False)
        except Exception as err:  # a truncated or foreign file: torch says why in many ways
            raise NaoLabError(f"behaviour.checkpoint={path}: not a policy file ({type(err).__name__}: "
                              f"{str(err).splitlines()[0] if str(err) else ''})") from None
        policy = data.get("policy") if isinstance(data, dict) else None
        if not isinstance(policy, dict) or "shape" not in policy:
            raise NaoLabError(f"behaviour.checkpoint={path}: not a policy file (no policy in it)")
        if policy.get("format", 0) > POLICY_FORMAT:
            raise NaoLabError(f"behaviour.checkpoint={path}: made by a newer nao-lab (policy format "
                              f"{policy['format']}; this one reads {POLICY_FORMAT})")
        return NeuralBehaviour(PolicyShape(**policy["shape"]), {k: np.asarray(v) for k, v in policy["weights"].items()},
                               policy["config"], bool(policy.get("observe_action", False)), str(path))


def policy_record(shape: PolicyShape, actor, config: str, observe_action: bool) -> dict:
    """What a policy file holds (``NeuralBehaviour.load`` reads it)."""
    return {"format": POLICY_FORMAT, "shape": asdict(shape), "config": config, "observe_action": observe_action,
            "weights": {k: v.detach().cpu().numpy().copy() for k, v in actor.state_dict().items()}}


def make_policy_env(spec, observe_action: bool = False):
    """The environment a policy acts in for ``spec`` (a ``WorldSpec``): ``NaoEnv`` with the task's
    environment task, truncated at the task's timeout."""
    from nao_lab.envs.nao_env import NaoEnv
    from nao_lab.robot.model import build_robot
    from nao_lab.tasks.getup import GetUpEnvTask, GetUpSettings
    from nao_lab.tasks.kick import KickEnvTask

    task = GetUpEnvTask(spec.task, spec.reward) if isinstance(spec.task, GetUpSettings) else KickEnvTask(spec.task, spec.reward)
    cycles = max(1, round(spec.task.timeout / spec.sim.cycle))
    return NaoEnv(robot=build_robot(spec.robot_type), sim=spec.sim, referee=spec.referee, server=spec.server,
                  start_pose=spec.task.start_pose, action_mode="targets", ball=spec.task.ball, task=task,
                  max_cycles=cycles, observe_action=observe_action)


class PolicyRunner:
    """Plays a policy's episodes in one environment; ``run`` returns the task's outcome record,
    as a slot task's ``run`` does (so the evaluators play either kind)."""

    def __init__(self, env) -> None:
        self.env = env
        self._low, self._high = env.action_space.low.astype(float), env.action_space.high.astype(float)

    def run(self, behaviour: NeuralBehaviour, seed: int, target: tuple[float, float] | None = None):
        env = self.env
        obs, _ = env.reset(seed=seed, options={"target": target} if target is not None else None)
        while True:
            obs, _, terminated, truncated, _ = env.step(to_targets(behaviour.act(obs), self._low, self._high))
            if terminated or truncated:
                return env.task.outcome
