"""A policy's environments as one TorchRL environment (a native ``EnvBase`` around ``NaoEnv``s).

Native rather than ``GymWrapper``, and batched: one ``NaoTorchEnv`` steps ``envs`` worlds in
turn, so TorchRL's per-step machinery (the policy's forward pass, the tensordicts, the specs) is
paid once for all of them; each world resets alone when its episode ends (``_reset`` mask).
Actions are in [-1, 1] (the policy's ``ActionMap`` maps them onto each world's joint targets). Besides the
observation, every step carries each world's running episode return and length and, on an
episode's last step, the task's outcome: ``success`` (a stand; a clean kick), ``score`` (the
get-up's time to stand, the kick's distance dx, the targeted kick's error) and ``fouls``; the
trainer reads them where ``done`` is set.

Seeding: ``set_seed(s)`` restarts the episode-seed sequence, so every episode's seed (hence its
noise) is a function of ``s`` and its index; a checkpoint boundary re-seeds and resets, which is
what lets a resumed run continue as an uninterrupted one (``nao_lab.optimisers.ppo``).
"""

from __future__ import annotations

import math

import numpy as np
import torch
from tensordict import TensorDict
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from nao_lab.behaviours.neural import ActionMap, PolicyShape
from nao_lab.tasks import policy_env

EPISODE_KEYS = ("episode_return", "episode_length", "success", "score", "fouls")


def outcome_figures(outcome) -> tuple[float, float, float]:
    """(success, score, fouls) of a task's outcome record (see the module's docstring)."""
    if outcome is None:
        return 0.0, math.nan, 0.0
    return float(outcome.success), float(outcome.score), float(outcome.fouls)


class NaoTorchEnv(EnvBase):
    """``envs`` copies of ``policy_env(spec, observe_action)`` under TorchRL, batch size [envs]."""

    def __init__(self, spec, observe_action: bool = False, seed: int = 0, envs: int = 1,
                 shape: PolicyShape | None = None) -> None:
        super().__init__(device="cpu", batch_size=torch.Size([envs]))
        self.envs = [policy_env(spec, observe_action) for _ in range(envs)]
        first = self.envs[0]
        n_obs, n_act = first.observation_space.shape[0], first.action_space.shape[0]
        shape = shape or PolicyShape(n_obs, n_act)  # the policy's action mapping (None: onto the ranges)
        self._maps = [ActionMap(shape, env) for env in self.envs]
        b = (envs,)
        scalar = {k: Unbounded(shape=b + (1,), dtype=torch.float32) for k in EPISODE_KEYS}
        self.observation_spec = Composite(observation=Unbounded(shape=b + (n_obs,), dtype=torch.float32), **scalar,
                                          shape=b)
        self.action_spec = Bounded(-1.0, 1.0, shape=b + (n_act,), dtype=torch.float32)
        self.reward_spec = Unbounded(shape=b + (1,), dtype=torch.float32)
        flag = Categorical(2, shape=b + (1,), dtype=torch.bool)
        self.done_spec = Composite(done=flag, terminated=flag.clone(), truncated=flag.clone(), shape=b)
        self._seeds = np.random.default_rng(seed)
        self._obs = np.zeros((envs, n_obs), np.float32)
        self._scalars = np.zeros((envs, len(EPISODE_KEYS)), np.float32)  # return, length, success, score, fouls

    def _set_seed(self, seed: int | None) -> None:
        self._seeds = np.random.default_rng(seed)

    def _out(self, **flags: np.ndarray) -> TensorDict:
        data = {"observation": torch.from_numpy(self._obs.copy())}
        scalars = torch.from_numpy(self._scalars.copy())
        for i, k in enumerate(EPISODE_KEYS):
            data[k] = scalars[:, i:i + 1]
        for k, v in flags.items():
            data[k] = torch.from_numpy(v)
        return TensorDict(data, batch_size=self.batch_size)

    def _reset(self, tensordict=None, **kwargs) -> TensorDict:
        mask = None if tensordict is None else tensordict.get("_reset", None)
        self._reset_worlds(range(len(self.envs)) if mask is None else np.nonzero(mask.reshape(-1).numpy())[0])
        zero = np.zeros((len(self.envs), 1), bool)
        return self._out(done=zero, terminated=zero.copy(), truncated=zero.copy())

    def _reset_worlds(self, which) -> None:
        for i in which:  # in order: the episode seeds follow the worlds' index
            self._obs[i], _ = self.envs[i].reset(seed=int(self._seeds.integers(2 ** 31)))
            self._maps[i].start()
            self._scalars[i] = 0.0

    def _step(self, tensordict: TensorDict) -> TensorDict:
        rewards, term, trunc = self._step_worlds(tensordict.get("action").detach().numpy())
        out = self._out(done=term | trunc, terminated=term, truncated=trunc)
        out.set("reward", torch.from_numpy(rewards))
        return out

    def _step_worlds(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Each world one step: (reward, terminated, truncated), each [envs, 1]; the observations and
        the episodes' figures updated in place."""
        n = len(self.envs)
        rewards = np.zeros((n, 1), np.float32)
        term, trunc = np.zeros((n, 1), bool), np.zeros((n, 1), bool)
        s = self._scalars
        s[:, 2:] = 0.0
        for i, env in enumerate(self.envs):
            obs, r, te, tr, _ = env.step(self._maps[i].targets(actions[i]))
            self._obs[i], rewards[i, 0], term[i, 0], trunc[i, 0] = obs, r, te, tr
            s[i, 0] += r
            s[i, 1] += 1
            if te or tr:
                s[i, 2:] = outcome_figures(env.task.outcome)
        return rewards, term, trunc

    def collect(self, sample, steps: int) -> TensorDict:
        """``steps`` steps of every world under ``sample`` (observations [envs, n_obs] -> actions
        [envs, n_act], plain tensors), a world whose episode ended reset at once: the batch
        TorchRL's ``Collector`` gives for this environment ([envs, steps]; the root's
        observation, figures and (all false) flags, the action, and under ``next`` the step's
        results before any reset), built once rather than a TensorDict a step; episodes go on
        across calls."""
        n, k = len(self.envs), len(EPISODE_KEYS)
        obs = np.empty((steps, n, self._obs.shape[1]), np.float32)
        next_obs = np.empty_like(obs)
        scalars, next_scalars = np.empty((steps, n, k), np.float32), np.empty((steps, n, k), np.float32)
        rewards, term, trunc = (np.empty((steps, n, 1), np.float32), np.empty((steps, n, 1), bool),
                                np.empty((steps, n, 1), bool))
        actions = torch.empty((steps,) + tuple(self.action_spec.shape), dtype=self.action_spec.dtype)
        for t in range(steps):
            obs[t], scalars[t] = self._obs, self._scalars
            with torch.no_grad():
                a = sample(torch.from_numpy(obs[t]))
            actions[t] = a
            rewards[t], term[t], trunc[t] = self._step_worlds(a.numpy())
            next_obs[t], next_scalars[t] = self._obs, self._scalars
            ended = np.nonzero((term[t] | trunc[t])[:, 0])[0]
            if len(ended):
                self._reset_worlds(ended)

        def columns(a: np.ndarray) -> torch.Tensor:  # [steps, envs, ...] -> [envs, steps, ...]
            return torch.from_numpy(np.ascontiguousarray(np.swapaxes(a, 0, 1)))

        false = torch.zeros((n, steps, 1), dtype=torch.bool)
        root = {"observation": columns(obs), "action": actions.transpose(0, 1).contiguous(),
                "done": false, "terminated": false.clone(), "truncated": false.clone()}
        term_t, trunc_t = columns(term), columns(trunc)
        after = {"observation": columns(next_obs), "reward": columns(rewards), "done": term_t | trunc_t,
                 "terminated": term_t, "truncated": trunc_t}
        s, ns = columns(scalars), columns(next_scalars)
        for i, key in enumerate(EPISODE_KEYS):
            root[key], after[key] = s[..., i:i + 1], ns[..., i:i + 1]
        return TensorDict({**root, "next": TensorDict(after, [n, steps])}, [n, steps])

    def close(self, *, raise_if_closed: bool = True) -> None:
        try:
            for env in self.envs:
                env.close()
        finally:
            super().close(raise_if_closed=raise_if_closed)
