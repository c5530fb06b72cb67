"""A league 2026 robot played in its world: stances, placements, and the facts found by playing it.

The MJCF gives a robot's joints, ranges, torques and masses (``nao_lab.robot.league_robots``);
what it does on the field has to be measured: the height its torso stands at in the zero and the
ready stance, the heights it lies at on its back and on its front, and so the height below which
it has fallen. ``measure`` plays each on the lean world (``LeanLink``, the server's physics to
the last digit): placed by the monitor, held by PD for ``SETTLE`` s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nao_lab.robot.facts import CYCLE  # the one cycle fact: the 2026 server keeps 20 ms (4 steps of world.xml's 5 ms)
from nao_lab.robot.league_robots import READY_BEND, LeagueRobotSpec
from nao_lab.sim.league_link import LeanLink, Layout
from nao_lab.sim.league_settings import LeagueWorldSettings

_GAINS = LeagueWorldSettings()  # conf/sim/league_mujoco.yaml: the gains a stance is held with, as a behaviour's targets
STAND_GAINS = {"legs": (_GAINS.kp_legs, _GAINS.kd_legs), "rest": (_GAINS.kp_rest, _GAINS.kd_rest)}
LIMP_GAINS = (5.0, 0.5)  # lying: joints only held against flopping
SETTLE = 3.0  # s a stance is held before its height is read
FIELD_SPOT = (-3.0, 0.0)  # m, where robots are placed: own half, clear of the ball's centre spot


def _is_leg(perceptor: str) -> bool:
    return perceptor[1] == "l"  # llj* / rlj*: the legs


def stance(spec: LeagueRobotSpec, layout: Layout, name: str) -> np.ndarray:
    """The (5, joints) command holding ``name`` ("zero", "ready" or "limp") in ``layout`` order."""
    if name not in ("zero", "ready", "limp"):
        raise ValueError(f"stance {name!r}: zero, ready or limp")
    command = np.zeros((5, len(layout.joints)))
    q = spec.pose_deg("bent_knees" if name == "ready" else "zero")
    for k_spec, j in enumerate(spec.joints):
        k = layout.joints.index(f"q_{j.perceptor}")
        command[0, k] = q[k_spec]
        command[2:4, k] = LIMP_GAINS if name == "limp" else STAND_GAINS["legs" if _is_leg(j.perceptor) else "rest"]
    return command


def placement(spec: LeagueRobotSpec, lying: str | None = None, team: str = "Left", unum: int = 1,
              offset: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> bytes:
    """The monitor's command putting the robot upright on its feet (2 cm up), or lying on its
    ``back`` or ``front`` (its torso turned 90 deg about the y axis, 30 cm up: it drops), on
    ``FIELD_SPOT`` moved by ``offset`` (dx m, dy m, a turn about the vertical in rad)."""
    dx, dy, yaw = offset
    x, y = FIELD_SPOT[0] + dx, FIELD_SPOT[1] + dy
    if lying is None:
        z, pitch = spec.torso_height + 0.02, 0.0
    elif lying in ("back", "front"):
        z, pitch = 0.3, math.radians(-90 if lying == "back" else 90)  # back: the chest (x) turned to the sky
    else:
        raise ValueError(f"lying={lying!r}: back or front")
    # the turn about z after the tilt about y: q = q_z(yaw) q_y(pitch), (w x y z)
    cz, sz, cy, sy = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    quat = (cz * cy, -sz * sy, cz * sy, sz * cy)
    return (f"(agent (unum {unum}) (team {team}) (move3d {x:.4f} {y:.4f} {z:.4f} "
            f"{' '.join(f'{v:.6f}' for v in quat)}))").encode()


@dataclass(frozen=True)
class LeagueRobotFacts:
    """What playing the robot shows (m, torso height as the server reports it)."""

    standing_height: float  # zero stance, after SETTLE s
    ready_height: float  # ready stance
    lying_back_height: float
    lying_front_height: float
    fall_height: float  # below this the robot has fallen: halfway between lying and the ready stance
    stands_zero: bool
    stands_ready: bool

    def lines(self) -> list[str]:
        return [f"stands at {self.standing_height:.3f} m (zero stance{'' if self.stands_zero else ': FALLS'}), "
                f"{self.ready_height:.3f} m (ready stance: knees {2 * READY_BEND:.0f} deg, arms down"
                f"{'' if self.stands_ready else ': FALLS'})",
                f"lies at {self.lying_back_height:.3f} m on its back, {self.lying_front_height:.3f} m on its front; "
                f"fallen below {self.fall_height:.3f} m"]


def hold(link: LeanLink, place: bytes, command: np.ndarray, seconds: float, seen: list | None = None) -> np.ndarray:
    """Torso heights, one a cycle, of the robot placed by ``place`` and held by ``command``
    (``seen``: each cycle's whole perception appended to it, from the placement on)."""
    z = link.layout.slices["pos"].start + 2
    heights = []
    for cycle in range(round(seconds / CYCLE)):
        got = link.perceive()
        heights.append(got[z])
        if seen is not None and cycle >= 2:
            seen.append(got)
        if cycle == 0:
            link.monitor(place)
        link.act(command)
    return np.array(heights[2:])  # from the cycle the placement shows


def measure(spec: LeagueRobotSpec) -> LeagueRobotFacts:
    """Play the robot in each stance and lying on each side, one after another on one lean world
    (each placement resets its pose, its joints and their speeds)."""
    out = {}
    with LeanLink(spec.name) as link:
        for key, lying, name in (("zero", None, "zero"), ("ready", None, "ready"), ("back", "back", "limp"),
                                 ("front", "front", "limp")):
            out[key] = hold(link, placement(spec, lying), stance(spec, link.layout, name), SETTLE)
    lying = max(out["back"][-1], out["front"][-1])
    fall = (lying + out["ready"][-1]) / 2
    return LeagueRobotFacts(float(out["zero"][-1]), float(out["ready"][-1]), float(out["back"][-1]),
                            float(out["front"][-1]), float(fall), bool(out["zero"].min() > fall),
                            bool(out["ready"].min() > fall))
