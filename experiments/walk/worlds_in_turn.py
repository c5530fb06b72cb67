"""Why PPO's collector runs below the raw environment's rate: plain ``NaoEnv`` steps of 1, 2, 4, 8
and 16 worlds stepped in turn (no TorchRL, no policy: actions drawn as the untrained policy draws
them), the bench's get-up environment (MuJoCo, either side), 8,192 cycles each.

    .venv/bin/python experiments/walk/worlds_in_turn.py
"""

from __future__ import annotations

import time

import numpy as np

from nao_lab.behaviours.neural import to_targets
from nao_lab.bench import _ppo_spec
from nao_lab.tasks import policy_env


def main() -> None:
    for n in (1, 2, 4, 8, 16):
        envs = [policy_env(_ppo_spec()) for _ in range(n)]
        rng = np.random.default_rng(0)
        lo, hi = envs[0].action_space.low.astype(float), envs[0].action_space.high.astype(float)
        for i, env in enumerate(envs):
            env.reset(seed=i)
        steps = 8192 // n
        t0 = time.perf_counter()
        for _ in range(steps):
            for env in envs:
                _, _, terminated, truncated, _ = env.step(to_targets(np.tanh(rng.normal(0.0, 0.607, len(lo))), lo, hi))
                if terminated or truncated:
                    env.reset(seed=int(rng.integers(2 ** 31)))
        print(f"{n:2d} worlds in turn: {steps * n / (time.perf_counter() - t0):.0f} cycles/s")
        for env in envs:
            env.close()


if __name__ == "__main__":
    main()
