"""The policy's networks (torch): the observation normaliser, the actor's and the critic's bodies,
and the lean sampling policy the collector runs. Module-level classes, so that the collector's
worker processes receive them by pickling."""

from __future__ import annotations

import math

import torch
from tensordict.nn import TensorDictModuleBase
from torch import nn

ACTIVATIONS = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU}


class ObsNorm(nn.Module):
    """Running mean and variance of the observations (Chan's parallel update), applied and clipped.
    The statistics are buffers: saved, and sent to the collector's workers, with the weights."""

    def __init__(self, n: int, clip: float) -> None:
        super().__init__()
        self.clip = clip
        self.register_buffer("mean", torch.zeros(n, dtype=torch.float64))
        self.register_buffer("var", torch.ones(n, dtype=torch.float64))
        self.register_buffer("count", torch.zeros((), dtype=torch.float64))

    @torch.no_grad()
    def update(self, x: torch.Tensor) -> None:
        x = x.reshape(-1, x.shape[-1]).to(torch.float64)
        n = x.shape[0]
        if n == 0:
            return
        mean, var = x.mean(0), x.var(0, unbiased=False)
        total = self.count + n
        delta = mean - self.mean
        self.var.copy_((self.var * self.count + var * n + delta ** 2 * self.count * n / total) / total)
        self.mean.add_(delta * n / total)
        self.count.copy_(total)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        std = torch.sqrt(self.var + 1e-8).to(x.dtype)
        return torch.clamp((x - self.mean.to(x.dtype)) / std, -self.clip, self.clip)


def _mlp(inputs: int, hidden, activation: str, out: int, gain: float) -> nn.Sequential:
    layers, width = [], inputs
    for h in hidden:
        layers += [nn.Linear(width, h), ACTIVATIONS[activation]()]
        width = h
    last = nn.Linear(width, out)
    layers.append(last)
    for m in layers:  # orthogonal initialisation with a small last layer: the usual PPO start
        if isinstance(m, nn.Linear):
            nn.init.orthogonal_(m.weight, math.sqrt(2) if m is not last else gain)
            nn.init.zeros_(m.bias)
    return nn.Sequential(*layers)


def make_networks(shape):
    """(normaliser, actor body, critic body) for a ``PolicyShape``: the actor's body maps an
    observation to the action distribution's location, the critic's to a value; both share the
    normaliser."""
    norm = ObsNorm(shape.observations, shape.obs_clip)
    actor = nn.Sequential(norm, _mlp(shape.observations, shape.hidden, shape.activation, shape.actions, 0.01))
    critic = nn.Sequential(norm, _mlp(shape.observations, shape.hidden, shape.activation, 1, 1.0))
    return norm, actor, critic


class SamplingPolicy(TensorDictModuleBase):
    """The policy the collector runs: the actor's location plus its state-independent noise,
    squashed as ``TanhNormal`` samples are (or left for the environment to clip). Leaner per step
    than the ``ProbabilisticActor`` (which the loss uses on whole minibatches); it holds the same
    modules, so the weights sent to the workers are the actor's. The actions' log-probabilities
    are computed afterwards, for the whole batch, by the actor's own distribution."""

    in_keys = ["observation"]
    out_keys = ["action"]

    def __init__(self, body: nn.Module, scale: nn.Module, squash: bool) -> None:
        super().__init__()
        self.body, self.scale, self.squash = body, scale, squash

    @torch.no_grad()
    def sample(self, observation: torch.Tensor) -> torch.Tensor:
        """Actions for a batch of observations (plain tensors: the one-process collector's way)."""
        from torchrl.modules.distributions.continuous import SafeTanhTransform

        loc, std = self.scale(self.body(observation))
        x = loc + std * torch.randn_like(loc)
        return SafeTanhTransform()(x) if self.squash else x

    def forward(self, td):
        td.set("action", self.sample(td.get("observation")))
        return td
