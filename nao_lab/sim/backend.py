"""The physics backend interface: what the league emulation needs from an engine.

A backend owns one world (ground, robot, optional ball) and knows nothing of the league's
rules: it applies motor speeds with a torque cap, steps one 20 ms control cycle and
reports raw state in SI units in the URDF frame. ``nao_lab.sim.simulator.Simulator``
adds the server's behaviour (command delay, speed clamp, self-collision referee,
sensors in league units) on top, so a second engine (MuJoCo, ODE) only implements this.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Callable, Protocol

import numpy as np


class Drag(StrEnum):
    """How an engine applies the server's body drag (-0.01 v, -0.01 omega on every body)."""

    bodies = "bodies"  # on each body, as the server
    lumped = "lumped"  # the sum on the torso, as if every body moved with it (fewer engine calls)
    off = "off"


def substeps(cycle: float, time_step: float) -> int:
    """Physics steps per control cycle; the step must divide the cycle (every engine's settings use it)."""
    if not (time_step > 0 and cycle > 0):
        raise ValueError(f"sim.time_step={time_step} and sim.cycle={cycle} must be > 0")
    n = round(cycle / time_step)
    if n < 1 or abs(n * time_step - cycle) > 1e-9:
        raise ValueError(f"sim.time_step={time_step} must divide the control cycle {cycle} s evenly")
    return n


@dataclass
class RawState:
    """One cycle's ground truth, SI units, world frame x forward / y left / z up.

    Arrays are views a backend may reuse on the next cycle: copy what you keep.
    """

    q: np.ndarray  # joint angles, rad, model joint order
    qd: np.ndarray  # joint speeds, rad/s
    torso_pos: np.ndarray  # (3,)
    torso_quat: np.ndarray  # (4,) x, y, z, w
    torso_rot: np.ndarray  # (3, 3) the same orientation as a matrix, torso -> world
    torso_lin_vel: np.ndarray  # (3,) world
    torso_ang_vel: np.ndarray  # (3,) world
    box_pos: np.ndarray  # (n_boxes, 3) centres of the collider boxes (``Backend.box_names`` order)
    box_rot: np.ndarray  # (n_boxes, 3, 3) rotation matrices body -> world
    head_pos: np.ndarray  # (3,)
    ball_pos: np.ndarray | None
    ball_vel: np.ndarray | None
    max_link_speed: float  # fastest body, m/s (for blow-up detection)
    # Ground contacts are read only when asked for (they cost a query): returns
    # (foot -> (point, force) in the foot frame, lowest contact point's z; negative = penetration).
    contacts: Callable[[], tuple[dict[str, tuple[np.ndarray, np.ndarray]], float]]
    touching: Callable[[], bool]  # does any body part touch the ground (read on demand)

    @property
    def foot_contacts(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        return self.contacts()[0]

    @property
    def min_ground_z(self) -> float:
        return self.contacts()[1]


@dataclass(frozen=True)
class Physics:
    """A world's physics as multiples of what its engine was built with (a trial's perturbed
    world; ``NOMINAL``: as built). Plain numbers, so every engine reads the same record."""

    mass: np.ndarray | None = None  # per body (model order): its mass and inertia times this; None: 1
    torque: np.ndarray | None = None  # per joint: its motor's maximum torque times this; None: 1
    friction: float = 1.0  # the robot-ground grip: Coulomb mu times this, or the server's slip divided by it
    softness: float = 1.0  # the robot-ground contact's softness (CFM, or Bullet's compliance) times this

    @property
    def nominal(self) -> bool:
        return self.mass is None and self.torque is None and self.friction == 1.0 and self.softness == 1.0


NOMINAL = Physics()


@dataclass(frozen=True)
class StartState:
    """A place to put the robot: base pose plus joint angles (rad, model order)."""

    torso_pos: tuple[float, float, float]
    torso_quat: tuple[float, float, float, float]
    q: tuple[float, ...]


class PhysicsBackend(Protocol):
    """One simulated world. Implementations: ``nao_lab.sim.pybullet_backend.PybulletBackend``."""

    cycle: float  # s, one control cycle
    box_names: tuple[str, ...]  # collider boxes the referee checks, in ``RawState.box_*`` order

    def place(self, start: StartState) -> None:
        """Teleport the robot (zero velocities, motors at rest)."""

    def shift(self, dx: float, dy: float, yaw: float) -> None:
        """Move the robot as it stands by (dx, dy) and turn it by ``yaw`` about the vertical (beam noise)."""

    def place_ball(self, pos: tuple[float, float, float] | None,
                   vel: tuple[float, float, float] | None = None) -> None:
        """Put the ball at ``pos`` (None: out of play), at rest or moving at ``vel`` without spin
        (as the server's trainer command sets it)."""

    def save(self) -> int:
        """Snapshot the whole world; returns a handle for ``restore``."""

    def restore(self, handle: int) -> None: ...

    def set_joint_speeds(self, speeds: np.ndarray) -> None:
        """Motor target speeds (rad/s, model joint order), reached with at most the joint's torque."""

    def step_cycle(self) -> None:
        """Advance one control cycle."""

    def state(self) -> RawState: ...

    def ball_contacts(self) -> tuple[str, ...]:
        """Names of the robot's bodies touching the ball now (() without a ball)."""

    def roll_ball(self, stop_speed: float, max_cycles: int,
                  each: Callable[[np.ndarray, np.ndarray], None] | None = None) -> tuple[np.ndarray, int]:
        """Continue the ball alone (out of the robot's reach) until slower than ``stop_speed``:
        (final position, cycles rolled). The robot's world is left as it is. ``each(pos, vel)``
        is called after every cycle rolled (a recorder watching), if given."""

    def perturb(self, physics: Physics) -> None:
        """Play on with ``physics`` (multiples of the world as built; ``NOMINAL`` restores it). Engines
        name what they can perturb in their settings' ``PERTURBS``."""

    def close(self) -> None: ...
