"""A league 2026 robot (T1, K1) in its world as a Gymnasium environment, on any league world.

The action is each joint's target angle in degrees (the MJCF's order, within its range), held
by the PD gains of the robot's stance (``nao_lab.sim.league_play.STAND_GAINS``); the server
applies a reply one cycle late, as it does. The observation is what the server tells its agent:
joint angles (deg) and speeds (deg/s), gyro (deg/s), accelerometer (m/s^2), the torso's
quaternion (w x y z) and height (m). ``reset`` places the robot by the monitor (standing, or
lying on its back or front: the fall a get-up starts from) a little off the spot and turned a
little (``start_noise``, seeded), holds its stance ``settle`` s, and starts the episode there.

``world`` chooses where the physics runs: ``lean`` (``LeanLink``: the server's physics without
its text), ``in_process`` (rcsssmj's own loop) or ``server`` (a real ``rcssservermj``); every
observation is the same number on each (tests/envs/test_league_env.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from nao_lab.robot.facts import CYCLE
from nao_lab.robot.league_robots import read_league_robot
from nao_lab.sim import league_play
from nao_lab.sim.league_link import InProcessLink, Layout, LeanLink, ServerLink

WORLDS = {"lean": LeanLink, "in_process": InProcessLink, "server": ServerLink}
STARTS = ("standing", "back", "front")


@dataclass(frozen=True)
class StartNoise:
    """How far a start is off its spot: uniform within +- these (the league's beam noise is 0)."""

    xy: float = 0.01  # m
    yaw: float = 2.0  # deg


class LeagueEnv(gym.Env):
    metadata = {"render_modes": []}

    def __init__(self, robot: str = "T1", start: str = "standing", world: str = "lean", settle: float = 1.0,
                 max_seconds: float = 10.0, start_noise: StartNoise = StartNoise()) -> None:
        if start not in STARTS:
            raise ValueError(f"start={start!r}: one of {', '.join(STARTS)}")
        if world not in WORLDS:
            raise ValueError(f"world={world!r}: one of {', '.join(WORLDS)}")
        if not (settle >= 0 and max_seconds > 0):
            raise ValueError(f"settle={settle} must be >= 0 and max_seconds={max_seconds} > 0")
        self.robot = read_league_robot(robot)
        self.start, self.world, self.settle, self.noise = start, world, settle, start_noise
        self.max_cycles = round(max_seconds / CYCLE)
        self.layout = Layout.of(self.robot)
        self._text = world != "lean"
        lo = np.array([math.degrees(j.range_rad[0]) for j in self.robot.joints])
        hi = np.array([math.degrees(j.range_rad[1]) for j in self.robot.joints])
        self.action_space = gym.spaces.Box(lo.astype(np.float32), hi.astype(np.float32), dtype=np.float32)
        self._lo, self._hi = lo, hi
        n = len(self.robot.joints)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(2 * n + 3 + 3 + 4 + 1,), dtype=np.float32)
        self._stand = league_play.stance(self.robot, self.layout, "ready")
        self._hold = self._stand if start == "standing" else league_play.stance(self.robot, self.layout, "limp")
        self.link = None
        self.cycles = 0
        self._last: np.ndarray | None = None

    # the world: started on the first reset, kept across episodes (a placement resets the robot)
    def _perceive(self) -> np.ndarray:
        got = self.link.perceive()
        return self.layout.perception(got) if self._text else got

    def _act(self, command: np.ndarray) -> None:
        self.link.act(self.layout.commands(command) if self._text else command)

    def _observation(self, p: np.ndarray) -> np.ndarray:
        s = self.layout.slices
        return np.concatenate([p[s["q"]], p[s["qd"]], p[s["gyro"]], p[s["acc"]], p[s["quat"]],
                               p[s["pos"]][2:]]).astype(np.float32)

    def _info(self, p: np.ndarray) -> dict:
        # the episode's own time: the world's clock runs on across episodes
        return {"torso_height": float(p[self.layout.slices["pos"]][2]), "time": self.cycles * CYCLE,
                "cycles": self.cycles}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if self.link is None:
            self.link = WORLDS[self.world](self.robot.name)
            self._last = self._perceive()
        dx, dy = self.np_random.uniform(-self.noise.xy, self.noise.xy, 2)
        yaw = math.radians(self.np_random.uniform(-self.noise.yaw, self.noise.yaw))
        lying = None if self.start == "standing" else self.start
        self.link.monitor(league_play.placement(self.robot, lying, offset=(float(dx), float(dy), yaw)))
        for _ in range(max(2, round(self.settle / CYCLE))):  # the placement shows after 2 cycles
            self._act(self._hold)
            self._last = self._perceive()
        self.cycles = 0
        return self._observation(self._last), self._info(self._last)

    def step(self, action):
        action = np.asarray(action, dtype=np.float64)
        if action.shape != self._lo.shape or not np.isfinite(action).all():
            raise ValueError(f"an action is {self._lo.size} finite joint targets (deg), not {action!r}")
        command = self._stand.copy()
        command[0] = np.clip(action, self._lo, self._hi)
        self._act(command)
        self._last = self._perceive()
        self.cycles += 1
        truncated = self.cycles >= self.max_cycles
        return self._observation(self._last), 0.0, False, truncated, self._info(self._last)

    def close(self) -> None:
        if self.link is not None:
            self.link.close()
            self.link = None
