"""What a recorder receives: one plain ``CycleRecord`` per cycle, copied out of the simulator.

The simulator reuses its buffers from cycle to cycle; a record owns its arrays, so a recorder
may keep it. Records are made only while a recorder is subscribed (``NaoEnv.recording``): with
none, the step loop does not build them. Body poses are every body of the model (not only the
referee's collider boxes), from the engine's joint angles and torso pose through the compiled
kinematic chain (hinge joints in reduced coordinates: the engine's own link poses, as tests/sim
checks).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from nao_lab.errors import NaoLabError
from nao_lab.robot.kinematics import ChainKernel
from nao_lab.robot.league_robots import LeagueRobotSpec
from nao_lab.robot.model import RobotModel
from nao_lab.sim.simulator import Perception

_DEG = 180.0 / math.pi
_PARKED = 50.0  # m: a ball this far out is parked out of play (the backends park it at 100 m), recorded as None


@dataclass(frozen=True)
class CycleRecord:
    """One cycle as the agent saw it (``rollout``: a cycle of the ball rolling on alone, the robot
    held as it was). World frame x forward, y left, z up; angles in degrees."""

    cycle: int  # cycles since the episode's reset (0: the reset itself)
    time: float  # s since the reset
    body_pos: np.ndarray  # (n_bodies, 3) m, centres, ``RecordMaker.body_names`` order
    body_rot: np.ndarray  # (n_bodies, 3, 3) body -> world (``quaternions`` turns a stack of them into x, y, z, w)
    q: np.ndarray  # deg, true joint angles, model order
    targets: np.ndarray | None  # deg, the joint targets commanded this cycle (None: speeds mode)
    ball_pos: np.ndarray | None  # m (None: no ball, or parked out of play)
    ball_vel: np.ndarray | None
    head_height: float  # m
    torso_tilt: float  # deg, the torso's axis from vertical
    fouls: tuple[tuple[float, tuple[str, str], float], ...]  # fouls that began this cycle: time, pair, depth m
    frozen: tuple[str, ...]  # joints held by the self-collision rule
    slot: int = -1  # the behaviour's slot being played (0-based; -1: none, before or after it)
    target_xy: tuple[float, float] | None = None  # m, world: the targeted kick's target
    reward_terms: dict[str, float] = field(default_factory=dict)  # this cycle's (an env task's), or the episode's at its end
    rollout: bool = False
    sim_failed: bool = False


class RecordMaker:
    """Builds ``CycleRecord``s for one robot (its kinematic chain compiled once)."""

    def __init__(self, robot: RobotModel) -> None:
        self.robot = robot
        self.body_names = tuple(b.name for b in robot.bodies)
        self._chain = ChainKernel(robot, self.body_names)
        self._joint_names = robot.joint_names

    def make(self, cycle: int, p: Perception, targets: np.ndarray | None, notes: dict) -> CycleRecord:
        raw = p.raw
        self._chain(raw.q, raw.qd, raw.torso_pos, raw.torso_rot, raw.torso_lin_vel, raw.torso_ang_vel)
        cos_tilt = min(1.0, max(-1.0, float(raw.torso_rot[2, 2])))
        frozen = tuple(n for n, f in zip(self._joint_names, p.frozen) if f) if p.frozen.any() else ()
        ball = p.ball_pos is not None and abs(p.ball_pos[0]) < _PARKED and abs(p.ball_pos[1]) < _PARKED
        return CycleRecord(
            cycle=cycle, time=float(p.time), body_pos=self._chain.pos.copy(), body_rot=self._chain.rot.copy(),
            q=raw.q * _DEG, targets=None if targets is None else targets * _DEG,
            ball_pos=np.array(p.ball_pos) if ball else None, ball_vel=np.array(raw.ball_vel) if ball else None,
            head_height=float(p.head_pos[2]), torso_tilt=math.degrees(math.acos(cos_tilt)),
            fouls=tuple((f.time, tuple(f.pair), float(f.depth)) for f in p.fouls), frozen=frozen,
            slot=int(notes.get("slot", -1)), target_xy=notes.get("target_xy"),
            reward_terms=dict(notes.get("reward_terms", {})), sim_failed=bool(p.sim_failed))

    @staticmethod
    def rolled(last: CycleRecord, cycle: int, time: float, ball_pos: np.ndarray, ball_vel: np.ndarray) -> CycleRecord:
        """A roll-out cycle: the robot as it was last seen, the ball where the roll-out world has it."""
        return CycleRecord(
            cycle=cycle, time=time, body_pos=last.body_pos, body_rot=last.body_rot, q=last.q, targets=last.targets,
            ball_pos=np.array(ball_pos), ball_vel=np.array(ball_vel), head_height=last.head_height,
            torso_tilt=last.torso_tilt, fouls=(), frozen=last.frozen, slot=last.slot, target_xy=last.target_xy,
            rollout=True)


class LeagueRecordMaker:
    """``CycleRecord``s of a league 2026 robot: its bodies where the lean world reports them
    (``LeagueWorldSettings.poses``), its angles as the server reports them."""

    def __init__(self, robot: LeagueRobotSpec) -> None:
        self.robot = robot
        self.body_names = tuple(robot.bodies)

    def make(self, cycle: int, p: Perception, targets: np.ndarray | None, notes: dict) -> CycleRecord:
        raw = p.raw
        if raw.body_pos is None:
            raise NaoLabError("a league robot's recording needs its bodies' poses: LeagueWorldSettings.recording()")
        cos_tilt = min(1.0, max(-1.0, float(raw.torso_rot[2, 2])))
        return CycleRecord(
            cycle=cycle, time=float(p.time), body_pos=np.array(raw.body_pos), body_rot=_matrices(raw.body_quat),
            q=np.array(p.q), targets=None if targets is None else targets * _DEG, ball_pos=None, ball_vel=None,
            head_height=float(p.head_pos[2]), torso_tilt=math.degrees(math.acos(cos_tilt)), fouls=(), frozen=(),
            slot=int(notes.get("slot", -1)), target_xy=notes.get("target_xy"),
            reward_terms=dict(notes.get("reward_terms", {})), sim_failed=bool(p.sim_failed))


def record_maker(robot):
    """The record maker of ``robot``'s family (a NAO's, a league 2026 robot's)."""
    return RecordMaker(robot) if isinstance(robot, RobotModel) else LeagueRecordMaker(robot)


def _matrices(wxyz: np.ndarray) -> np.ndarray:
    """(n, 4) unit quaternions w, x, y, z -> (n, 3, 3) rotation matrices."""
    q = np.asarray(wxyz, float)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                     np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                     np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], 1)


def outcome_terms(outcome) -> dict[str, float]:
    """An episode's outcome record (a task's, a frozen dataclass) as the numbers its end carries."""
    out = {}
    for f in fields(outcome):
        v = getattr(outcome, f.name)
        if isinstance(v, (bool, int, float)) and not isinstance(v, str):
            out[f.name] = float(v)
    return out


def quaternions(rot: np.ndarray) -> np.ndarray:
    """(n, 3, 3) rotation matrices -> (n, 4) unit quaternions x, y, z, w (Shepperd's method: each
    row from its largest of w, x, y, z, so that no row divides by a small number)."""
    m = rot
    d0, d1, d2 = m[:, 0, 0], m[:, 1, 1], m[:, 2, 2]
    # 4 q_i^2 for (w, x, y, z), and the pairwise sums / differences
    sq = np.stack([1 + d0 + d1 + d2, 1 + d0 - d1 - d2, 1 - d0 + d1 - d2, 1 - d0 - d1 + d2], axis=1)
    a, b, c = m[:, 2, 1] - m[:, 1, 2], m[:, 0, 2] - m[:, 2, 0], m[:, 1, 0] - m[:, 0, 1]  # 4 w x, 4 w y, 4 w z
    e, f, g = m[:, 0, 1] + m[:, 1, 0], m[:, 0, 2] + m[:, 2, 0], m[:, 1, 2] + m[:, 2, 1]  # 4 x y, 4 x z, 4 y z
    k = np.argmax(sq, axis=1)
    s = 2.0 * np.sqrt(np.maximum(sq[np.arange(len(m)), k], 1e-300))  # 4 q_k
    rows = np.stack([
        np.stack([a, b, c, sq[:, 0]], axis=1),  # k = w: (4wx, 4wy, 4wz, 4w^2) / 4w
        np.stack([sq[:, 1], e, f, a], axis=1),  # k = x
        np.stack([e, sq[:, 2], g, b], axis=1),  # k = y
        np.stack([f, g, sq[:, 3], c], axis=1),  # k = z
    ])[k, np.arange(len(m))] / s[:, None]
    return rows / np.linalg.norm(rows, axis=1, keepdims=True)
