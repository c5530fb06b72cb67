"""``optimiser=ppo``'s settings (the ``optimiser`` group's schema), apart from the trainer so that
composing a config does not import torch."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Optional

from nao_lab.behaviours.neural import ActionMode, Activation, Distribution, PolicyShape
from nao_lab.settings import CONF, above, at_least, coerce_fields, defaults_from, fraction, within


class Logger(StrEnum):
    csv = "csv"
    tensorboard = "tensorboard"
    none = "none"


@dataclass(frozen=True)
@defaults_from("optimiser/ppo")
class PpoSettings:
    """The ``optimiser`` group's schema for ``optimiser=ppo``; defaults from ``conf/optimiser/ppo.yaml``
    (which documents each), Table 5.2's where it gives them."""

    name: str = CONF
    frames_per_batch: int = within(CONF, 1, 1_000_000)
    total_frames: int = within(CONF, 1, 10**11)
    max_wall_time: float = within(CONF, 0.0, 1e7)
    epochs: int = within(CONF, 1, 10_000)
    minibatch: int = within(CONF, 1, 1_000_000)
    lr: float = above(CONF)
    clip: float = above(CONF)
    entropy: float = at_least(CONF)
    gamma: float = within(CONF, 0.0, 1.0, open_lo=True)
    lmbda: float = fraction(CONF)
    critic_coeff: float = at_least(CONF)
    max_grad_norm: float = at_least(CONF)
    normalize_advantage: bool = CONF
    compile: bool = CONF
    hidden: tuple[int, ...] = within(CONF, 1, 4096)  # each layer's width
    activation: Activation = CONF
    distribution: Distribution = CONF
    init_log_std: float = CONF
    obs_clip: float = CONF
    action_mode: ActionMode = CONF
    delta_max: float = CONF
    observe_action: bool = CONF
    noisy_training: bool = CONF
    workers: int = within(CONF, 0, 4096)
    envs_per_worker: int = within(CONF, 1, 4096)
    seed: int = within(CONF, 0, 2**32 - 1)
    eval_every: int = within(CONF, 1, 10**9)
    eval_episodes: int = within(CONF, 1, 100_000)
    checkpoint_every: int = within(CONF, 1, 10**9)
    logger: Logger = CONF
    summary_trials: int = within(CONF, 0, 1_000_000)
    init_policy: Optional[str] = CONF
    teachers: tuple[str, ...] = CONF
    teacher_episodes: int = within(CONF, 1, 1_000_000)
    teacher_noise: float = at_least(CONF)
    imitation_epochs: int = within(CONF, 1, 1_000_000)
    imitation_minibatch: int = within(CONF, 1, 1_000_000)
    imitation_lr: float = above(CONF)
    imitation_rounds: int = within(CONF, 0, 1000)

    def __post_init__(self) -> None:
        coerce_fields(self, "optimiser")
        if self.minibatch > self.frames_per_batch:
            raise ValueError(f"optimiser.minibatch={self.minibatch} exceeds optimiser.frames_per_batch="
                             f"{self.frames_per_batch}")
        if self.init_policy and self.teachers:
            raise ValueError("optimiser.init_policy and optimiser.teachers are two warm starts: choose one")
        if self.frames_per_batch % (self.envs_per_worker * max(1, self.workers)):
            raise ValueError(f"optimiser.frames_per_batch={self.frames_per_batch} must be a multiple of "
                             f"optimiser.workers x optimiser.envs_per_worker ({max(1, self.workers)} x {self.envs_per_worker})")
        if self.workers < 0:
            raise ValueError(f"optimiser.workers={self.workers} must be >= 0 (0: all cores)")
        if self.action_mode == ActionMode.residual and not self.teachers:
            raise ValueError("optimiser.action_mode=residual corrects reference get-ups: give them as optimiser.teachers "
                             "(slot get-up XMLs, one per side)")
        if not self.delta_max > 0:
            raise ValueError(f"optimiser.delta_max={self.delta_max} must be > 0 deg")
        if not self.hidden or min(self.hidden) < 1:
            raise ValueError(f"optimiser.hidden={list(self.hidden)} must list layer widths >= 1")

    def shape(self, observations: int, actions: int, references: tuple[tuple[str, str], ...] = ()) -> PolicyShape:
        return PolicyShape(observations, actions, tuple(self.hidden), self.activation, self.distribution,
                           self.init_log_std, self.obs_clip, self.action_mode, self.delta_max, references)
