"""Neural behaviours: a policy network from observation to joint targets, and what plays it.

A policy file (``policy.pt``, written by ``optimiser=ppo``; its checkpoints hold the same) is a
dict of plain data saved by ``torch.save`` and read back by torch's weights-only unpickler
(``nao_lab.plain_files``: a file holding any other object is refused unread): the network's
shape (``PolicyShape``), its weights (tensors) with the observation normaliser's statistics, and
the config of the run that made it (robot, engine, server, task, reward), so that ``mode=evaluate behaviour=neural behaviour.checkpoint=<file>``
plays it in the world it was trained in. The policy's actions are in [-1, 1], mapped linearly
onto the controlled joints' league ranges (``to_targets``), with ``action_mode=delta`` onto a
step of at most ``delta_max`` degrees from last cycle's targets, or with ``residual`` from a
reference slot get-up's targets of the cycle (the file carries the references' text); all through
``ActionMap``. Played, it acts deterministically (the distribution's mode).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any, Optional

import numpy as np

from nao_lab.behaviours.reference import SlotTeacher
from nao_lab.errors import NaoLabError
from nao_lab.plain_files import NotPlain, NotTensorFile, load_tensors, plain
from nao_lab.settings import CONF, coerce_fields, defaults_from

# the policy file's layout; a newer one is refused in one line (2: a residual policy's references;
# 3: plain data only, read weights-only: older files held numpy arrays and enums as pickled objects)
POLICY_FORMAT = 3


@dataclass(frozen=True)
@defaults_from("behaviour/neural")
class NeuralBehaviourSettings:
    """``behaviour=neural``: the policy file mode=evaluate and mode=replay play."""

    name: str = CONF
    checkpoint: Optional[str] = CONF  # a policy.pt or checkpoint.pt of an optimiser=ppo run

    @property
    def source(self) -> Optional[str]:
        """The policy file mode=evaluate and mode=replay play."""
        return self.checkpoint

    PLAYED_WITH = ()  # a policy records its own world in its file


class Activation(StrEnum):
    tanh = "tanh"
    relu = "relu"
    elu = "elu"


class ActionMode(StrEnum):
    absolute = "absolute"  # the action in [-1, 1] spans each joint's league range (0: the middle of it)
    delta = "delta"  # the action moves each target from last cycle's by up to delta_max deg (0: hold)
    residual = "residual"  # the action moves each target from a reference get-up's by up to delta_max deg (0: play it)


class Distribution(StrEnum):
    tanh_normal = "tanh_normal"  # a Normal squashed by tanh into [-1, 1]
    clipped_normal = "clipped_normal"  # a Normal whose samples are clipped to [-1, 1] by the environment


@dataclass(frozen=True)
@defaults_from("optimiser/ppo")
class PolicyShape:
    """What builds the networks again: sizes, activation, distribution; a policy file carries all of
    it (the defaults, PPO's own in ``conf/optimiser/ppo.yaml``, serve a shape built in code)."""

    observations: int
    actions: int
    hidden: tuple[int, ...] = CONF
    activation: Activation = CONF
    distribution: Distribution = CONF
    init_log_std: float = CONF
    obs_clip: float = CONF
    action_mode: ActionMode = CONF
    delta_max: float = CONF  # deg per cycle (action_mode=delta), or from the reference (residual)
    references: tuple[tuple[str, str], ...] = ()  # residual: (side, behaviour file's text) per side the task falls to

    def __post_init__(self) -> None:
        coerce_fields(self, "optimiser")


class ActionMap:
    """A policy's actions in [-1, 1] -> joint targets (deg) of one environment (a ``NaoEnv``), by
    its shape's ``action_mode``: across the league ranges; a step from last cycle's targets (the
    environment's ``commanded``, read only then); or a step from the reference motion's target of
    this cycle (residual: the reference of the side the episode falls to, begun by ``start``).
    Call ``start()`` after each reset, then ``targets`` once a cycle."""

    def __init__(self, shape: PolicyShape, env) -> None:
        self.shape, self.env = shape, env
        self.low, self.high = env.action_space.low.astype(float), env.action_space.high.astype(float)
        self._references: dict[str, Any] = {}
        if shape.action_mode == ActionMode.residual:
            self._references = {side: SlotTeacher.from_xml(text, env.robot, f"the policy's {side} reference")
                                for side, text in shape.references}
        self._reference = None
        self._base: np.ndarray | None = None  # the reference's target this cycle, until sent

    def start(self) -> None:
        """The episode has begun (after ``env.reset``): a residual policy's reference starts with it."""
        if not self._references:
            return
        side = getattr(self.env.task, "side", None)
        self._reference = self._references.get(None if side is None else str(side))
        if self._reference is None:
            raise NaoLabError(f"a residual policy's references get up from the {' and '.join(self._references)}; "
                              f"this episode starts {side if side is not None else 'from no fall'}")
        self._reference.start(self.env)
        self._base = None

    def _reference_targets(self) -> np.ndarray:
        if self._reference is None:
            raise NaoLabError("a residual policy's action map needs start() after each reset")
        if self._base is None:  # once a cycle: the reference's clock advances with it
            self._base = self._reference.targets(self.env)
        return self._base

    def targets(self, action: np.ndarray) -> np.ndarray:
        """This cycle's targets for ``action`` (clipped to [-1, 1]), within the ranges."""
        mode = self.shape.action_mode
        if mode == ActionMode.absolute:  # to_targets clips the action itself
            return to_targets(action, self.low, self.high)
        a = np.clip(np.asarray(action, float), -1.0, 1.0)
        if mode == ActionMode.delta:
            base = self.env.commanded
        else:
            base, self._base = self._reference_targets(), None
        return np.clip(base + self.shape.delta_max * a, self.low, self.high)

    def action_of(self, targets: np.ndarray) -> np.ndarray:
        """The action that sends ``targets`` this cycle (``targets``' inverse, clipped to [-1, 1]): a
        teacher's label. Call it before this cycle's ``targets``."""
        mode = self.shape.action_mode
        t = np.asarray(targets, float)
        if mode == ActionMode.absolute:
            return np.clip(2.0 * (t - self.low) / (self.high - self.low) - 1.0, -1.0, 1.0)
        base = self.env.commanded if mode == ActionMode.delta else self._reference_targets()
        return np.clip((t - base) / self.shape.delta_max, -1.0, 1.0)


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
    def load(path: str | Path, key: str = "behaviour.checkpoint") -> "NeuralBehaviour":
        """A policy file (or a checkpoint holding one); a missing, malformed or unsafe one is one
        line naming the setting ``key`` that gave it."""
        return NeuralBehaviour.from_record(NeuralBehaviour.read(path, key).get("policy"), f"{key}={path}", str(path))

    @staticmethod
    def read(path: str | Path, key: str) -> dict:
        """A policy file's (or checkpoint's) whole record, plain data; one line naming ``key`` otherwise."""
        p = Path(path)
        if not p.exists():
            raise NaoLabError(f"{key}={path}: no such file (a policy.pt or checkpoint.pt of an "
                              "optimiser=ppo run)")
        try:
            return load_tensors(p, f"{key}={path}")
        except NotPlain as err:
            raise NaoLabError(f"{err}; a policy file written before format 3 that you trust converts with: "
                              f"python -m nao_lab.behaviours.convert {path}") from None
        except NotTensorFile as err:
            raise NaoLabError(f"{key}={path}: not a policy file ({path} {err.reason})") from None

    @staticmethod
    def from_record(policy, where: str, source: str = "") -> "NeuralBehaviour":
        """The behaviour of a policy record (``policy_record``), checked field by field."""
        if not isinstance(policy, dict) or not isinstance(policy.get("shape"), dict):
            raise NaoLabError(f"{where}: not a policy file (no policy in it)")
        fmt = policy.get("format", 0)
        if not isinstance(fmt, int) or fmt > POLICY_FORMAT:
            raise NaoLabError(f"{where}: made by a newer nao-lab (policy format {fmt}; this one reads {POLICY_FORMAT})")
        weights, config = policy.get("weights"), policy.get("config")
        if not isinstance(weights, dict) or not isinstance(config, str):
            raise NaoLabError(f"{where}: not a policy file (its weights or config are missing)")
        try:
            shape = PolicyShape(**policy["shape"])
            arrays = {str(k): v.numpy() if hasattr(v, "numpy") else np.asarray(v) for k, v in weights.items()}
        except (TypeError, ValueError) as err:
            raise NaoLabError(f"{where}: not a policy file ({str(err).splitlines()[0]})") from None
        return NeuralBehaviour(shape, arrays, config, bool(policy.get("observe_action", False)), source)


def policy_record(shape: PolicyShape, actor, config: str, observe_action: bool) -> dict:
    """What a policy file holds (``NeuralBehaviour.load`` reads it): plain data, weights as tensors."""
    return plain({"format": POLICY_FORMAT, "shape": asdict(shape), "config": config, "observe_action": observe_action,
                  "weights": {k: v.detach().cpu().clone() for k, v in actor.state_dict().items()}})
