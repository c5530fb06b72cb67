"""Actuation as on the league server: speed commands, their clamp and their delay.

The server's hinge effector takes one target speed (rad/s) per joint, clamps it to the
joint's maximum, and keeps the last command until a new one is realised; a command sent
in reply to perception k acts from the step after perception k+1 (one cycle late,
fidelity_notes.md). League agents turn target angles into such commands themselves:
``TargetTracker`` does it the way FC Portugal's agent does (position error minus what the
commands still in flight will move, over one cycle, capped at the joint's speed limit).
"""

from __future__ import annotations

from collections import deque

import numpy as np


class CommandDelay:
    """Realises each command ``delay`` cycles after it was sent; ``None`` keeps the last one."""

    def __init__(self, n_joints: int, delay: int) -> None:
        if delay < 0:
            raise ValueError(f"server.action_delay={delay} must be >= 0 cycles")
        self.delay = delay
        self._n = n_joints
        self.reset()

    def reset(self) -> None:
        self.current = np.zeros(self._n)
        self._queue: deque[np.ndarray | None] = deque([None] * self.delay)

    def push(self, command: np.ndarray | None) -> np.ndarray:
        """Send ``command``; returns the speeds in force during the coming step."""
        self._queue.append(None if command is None else np.asarray(command, float))
        realised = self._queue.popleft()
        if realised is not None:
            self.current = realised
        return self.current

    @property
    def in_flight(self) -> np.ndarray:
        """Sum of the commands sent but not yet realised (each will act for one cycle or more)."""
        if self.delay == 1:  # the league's case, on the hot path
            pending = self._queue[0]
            return self.current if pending is None else pending
        out = np.zeros(self._n)
        last = self.current
        for cmd in self._queue:
            last = last if cmd is None else cmd
            out += last
        return out


class TargetTracker:
    """Turns target angles (rad) into capped speed commands (rad/s), as league agents do.

    speed = (target - q - predicted motion of the commands in flight) / cycle, clipped to
    the joint's speed limit; with a one-cycle delay that is FC Portugal's direct control.
    """

    def __init__(self, max_speed: np.ndarray, cycle: float, gain: float = 1.0) -> None:
        self.max_speed = np.asarray(max_speed, float)
        self.cycle = cycle
        self.gain = gain

    def __call__(self, target: np.ndarray, q: np.ndarray, in_flight: np.ndarray) -> np.ndarray:
        error = target - q - in_flight * self.cycle
        return np.clip(self.gain * error / self.cycle, -self.max_speed, self.max_speed)
