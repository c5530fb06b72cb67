"""The NAO on the league's own server, rcssserver3d (``sim=simspark``): the judge of a NAO skill.

``SimsparkSimulator`` has ``Simulator``'s face (``reset(pose, rng)``, ``step(speeds)``,
``step_targets(q)``, ``last``, ``cycle``), so every task, mode and optimiser plays on the real server
as on the emulated ones; the server does what ``Simulator`` emulates (the command's one-cycle delay,
the speed caps, the physics). What this adds, and why:

- Starts are built afresh each episode, as an agent on the server must: the trainer holds the robot
  upright in the air (its ``move``, which also stills it) until its joints reach the pose's, then sets
  it down on its feet (the beam noise moves and turns that place), then the pose's settle as
  ``Simulator._build`` does (a real fall for the fall poses, FC Portugal's Get_Up state 0 after it
  where the pose says). The trainer cannot turn a robot over, so the placed-lying starts are refused.
- The perception is the server's: joints (deg), gyro, accelerometer and foot forces as it sends them;
  the head's position and the ball's are the vision's ground truth (the build's settings send them
  every cycle); the torso's pose comes from the monitor stream (a message every cycle), the body
  boxes from it and the joint angles through the model's chain, and the speeds from differences.
- The server's settings run no referee (a foul would end the trial's play mode), so nao-lab's own
  (``SelfCollisionReferee``, the 2019 rule) judges the boxes each cycle, and a fouled robot's joints
  are commanded still as the rule holds them. The ball's contacts are not reported: ``None``.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable

import numpy as np

from nao_lab.errors import NaoLabError
from nao_lab.robot import facts as F
from nao_lab.robot.kinematics import body_poses, box_corners, lowest_point
from nao_lab.robot.model import RobotModel
from nao_lab.settings import CONF, check_bounds, defaults_from, within
from nao_lab.sim.actuation import TargetTracker
from nao_lab.sim.backend import RawState
from nao_lab.sim.poses import (READY_CALM_CYCLES, READY_CALM_GYRO, READY_MAX_CYCLES, READY_TOLERANCE, StartPose,
                               named_joint_angles, start_pose)
from nao_lab.sim.referee import RefereeSettings, SelfCollisionReferee
from nao_lab.sim.sexp import parse
from nao_lab.sim.simspark_server import SimsparkAgent, SimsparkDied, SimsparkMonitor, SimsparkServer
from nao_lab.sim.simulator import Perception, ServerSettings, sensor_noise

_DEG = 180.0 / math.pi
_RAD = math.pi / 180.0
_TO_RSG = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # URDF (x fwd, y left) -> rsg (x right, y fwd)
SPOT = (-12.0, 0.0)  # m, where the robot is set down: its own half, 27 m of field ahead for a kick
BALL_AWAY = (0.0, 9.0)  # m, where the ball waits while the robot is placed: on the touch line, out of reach
AIR = 0.05  # m above its standing height the robot is held while its joints reach the pose
AIR_TOLERANCE = 0.5  # deg: the joints have reached the pose (at most AIR_CYCLES cycles)
AIR_CYCLES = 60
LYING_POSES = ("lying_face_up", "lying_face_down")  # placed on the back or front: the trainer cannot turn a robot over
JOIN_CYCLES = 50  # cycles after joining within which the monitor must show the robot
GROUND = 0.01  # m: a box corner this low is on the ground (the server sends foot forces only)


@dataclass(frozen=True)
@defaults_from("sim/simspark")
class SimsparkSettings:
    """The ``sim`` group's schema for ``sim=simspark`` (``conf/sim/simspark.yaml`` documents each)."""

    engine: str = CONF
    root: str | None = CONF  # the build's ROOT (../shared/simspark/build.sh) or an install prefix; null: look
    start_timeout: float = within(CONF, 1.0, 600.0)  # s a server has to listen on its ports

    def __post_init__(self) -> None:
        check_bounds(self, "sim")
        if self.engine != "simspark":
            raise ValueError(f"sim.engine={self.engine!r}: these are rcssserver3d's settings")

    @property
    def cycle(self) -> float:
        return F.CYCLE


class _Monitor:
    """The torso's pose from the monitor stream: its scene graph sent whole (``RSG``), then each
    cycle the transforms that changed (``RDS``), in the same order. The torso is the Transform above
    the one holding its mesh (that one only turns the mesh), found once in the whole scene."""

    def __init__(self, mesh: bytes) -> None:
        self.mesh = mesh
        self.path: list[int] | None = None  # child indices from the scene's top to the torso
        self.local: list[np.ndarray] | None = None  # the transforms along it

    def feed(self, message: bytes) -> None:
        top = parse(message)
        for i, item in enumerate(top[:-1]):
            if isinstance(item, list) and item and item[0] in (b"RSG", b"RDS"):
                nodes = top[i + 1]
                if item[0] == b"RSG":
                    self._index(nodes)
                elif self.path is not None:
                    self._update(nodes)
                return

    @staticmethod
    def _children(node: list) -> list:
        return [x for x in node if isinstance(x, list) and x and x[0] == b"nd"]

    @staticmethod
    def _slt(node: list) -> np.ndarray | None:
        for x in node:
            if isinstance(x, list) and x and x[0] == b"SLT":
                return np.array([float(v) for v in x[1:17]]).reshape(4, 4).T  # column-major
        return None

    def _index(self, nodes: list) -> None:
        def find(kids: list, path: list[int]) -> list[int] | None:
            for k, node in enumerate(kids):
                if any(isinstance(x, list) and x[:2] == [b"load", self.mesh] for x in node):
                    return path + [k]
                found = find(self._children(node), path + [k])
                if found is not None:
                    return found
            return None

        mesh_path = find(self._children([b"nd", *nodes]), [])
        if mesh_path is None or len(mesh_path) < 3:
            self.path = self.local = None
            return
        self.path = mesh_path[:-2]  # the mesh's node, then the Transform that turns it: the torso above
        self.local, kids = [], self._children([b"nd", *nodes])
        for k in self.path:
            node = kids[k]
            m = self._slt(node)
            self.local.append(np.eye(4) if m is None else m)
            kids = self._children(node)

    def _update(self, nodes: list) -> None:
        kids = self._children([b"nd", *nodes])
        for depth, k in enumerate(self.path):
            if k >= len(kids):
                return  # a scene that changed shape: the next whole one re-indexes it
            node = kids[k]
            m = self._slt(node)
            if m is not None:
                self.local[depth] = m
            kids = self._children(node)

    def torso(self) -> np.ndarray | None:
        """The torso's world 4x4 (rsg axes: x right, y forward), or None before the scene is known."""
        if self.local is None:
            return None
        out = np.eye(4)
        for m in self.local:
            out = out @ m
        return out


_NUMBER = rb"(-?[0-9.]+(?:e[-+]?[0-9]+)?)"
_HJ = re.compile(rb"\(HJ \(n (\w+)\) \(ax " + _NUMBER + rb"\)\)")
_VEC = {name: re.compile(rb"\(" + name + rb" \(n \w+\) \(" + key + rb" " + b" ".join([_NUMBER] * 3) + rb"\)\)")
        for name, key in ((b"GYR", b"rt"), (b"ACC", b"a"))}
_FRP = re.compile(rb"\(FRP \(n (\w+)\) \(c " + b" ".join([_NUMBER] * 3) + rb"\) \(f " + b" ".join([_NUMBER] * 3) + rb"\)\)")
_TIME = re.compile(rb"\(time \(now " + _NUMBER + rb"\)\)")
_TRUTH = {name: re.compile(rb"\(" + name + rb" " + b" ".join([_NUMBER] * n) + rb"\)")
          for name, n in ((b"mypos", 3), (b"myorien", 1), (b"ballpos", 3))}
FEET = {b"lf": "lfoot", b"rf": "rfoot"}  # the force sensors' names -> the feet


class SimsparkSimulator:
    """One NAO on one rcssserver3d of its own (started on the first reset, kept across episodes)."""

    def __init__(self, robot: RobotModel, settings: SimsparkSettings, referee: RefereeSettings,
                 server: ServerSettings, ball: bool = False) -> None:
        self.robot, self.settings, self.server = robot, settings, server
        self.ball = ball
        self.cycle = F.CYCLE
        self.box_names = tuple(b.name for b in robot.bodies if b.collider and b.shape == "box")
        self._box_size = [robot.body[n].size for n in self.box_names]
        self.referee = SelfCollisionReferee(robot, self.box_names, referee)
        self.max_speed = np.array([j.max_speed for j in robot.joints])
        self.tracker = TargetTracker(self.max_speed, self.cycle)
        self._index = {j.name.encode(): k for k, j in enumerate(robot.joints)}
        self._effectors = [j.effector.encode() for j in robot.joints]
        self._torso_name = robot.bodies[0].name
        self._sent = np.zeros(len(robot.joints))  # the speeds sent last cycle: in flight, realised next step
        self._frozen = np.zeros(len(robot.joints), bool)
        self._hold = np.zeros(len(robot.joints))
        self._was_frozen = np.zeros(len(robot.joints), bool)
        self._world: tuple[SimsparkServer, SimsparkAgent, SimsparkMonitor] | None = None
        self._scene = _Monitor(f"models/naobody{robot.type_id}.obj".encode())
        self._seen = 0  # monitor messages read
        self._prev: tuple[np.ndarray, np.ndarray, np.ndarray | None] | None = None  # q, torso, ball of the last cycle
        self._ball_known: np.ndarray | None = None  # a placement not yet in the server's reply
        self.time, self._cycles = 0.0, 0
        self.last: Perception | None = None

    # -- the world ----------------------------------------------------------------------
    def _start(self) -> None:
        server = SimsparkServer(self.settings.root, self.settings.start_timeout)
        try:
            monitor = SimsparkMonitor(server.monitor_port)
            agent = SimsparkAgent(server.agent_port, self.robot.type_id)
        except BaseException:
            server.close()
            raise
        self._world = (server, agent, monitor)
        self._seen = 0
        for _ in range(JOIN_CYCLES):  # the monitor sends the scene whole a cycle or two after the robot joins
            for m in self._exchange(b"")[1]:
                self._scene.feed(m)
            if self._scene.torso() is not None:
                return
        self.close()
        raise SimsparkDied(f"rcssserver3d's monitor stream showed no NAO torso within {JOIN_CYCLES} cycles of its joining")

    @property
    def pids(self) -> list[int]:
        return [self._world[0].pid] if self._world is not None else []

    def _exchange(self, commands: bytes) -> tuple[bytes, bytes | None]:
        """One cycle: the reply, then the server's next perception and the monitor's message of it."""
        server, agent, monitor = self._world
        try:
            data = agent.act(commands)
            messages = monitor.wait_for(self._seen)
        except SimsparkDied as err:
            raise SimsparkDied(f"{err} ({'running' if server.alive() else 'exited'})") from None
        self._seen = monitor.count
        return data, messages

    def _trainer(self, command: str) -> None:
        self._world[2].trainer(command)

    # -- episodes ------------------------------------------------------------------------
    def reset(self, pose: str, rng: np.random.Generator | None = None) -> Perception:
        """A start pose built afresh on the server (the module's docstring), with beam noise from ``rng``."""
        if pose in LYING_POSES:
            raise NaoLabError(f"start pose {pose}: rcssserver3d's trainer cannot lay a robot down; start from a real "
                              f"fall (fall_back, fall_forward)")
        spec = start_pose(pose)
        if self._world is None:
            self._start()
        if self.ball:
            self._trainer(f"(ball (pos {BALL_AWAY[0]} {BALL_AWAY[1]} {F.BALL_RADIUS}) (vel 0 0 0))")
        self._build(spec, rng)
        return self.last

    def _begin(self) -> None:
        self.referee.reset()
        self._frozen[:] = False
        self._was_frozen[:] = False
        self.time, self._cycles = 0.0, 0

    def _build(self, pose: StartPose, rng: np.random.Generator | None) -> None:
        q = named_joint_angles(self.robot, pose.joints)
        standing = -lowest_point(self.robot, q, np.eye(3)) + pose.drop
        s = self.server
        x, y, turn = SPOT[0], SPOT[1], 0.0
        if rng is not None and (s.beam_noise_xy > 0 or s.beam_noise_angle > 0):
            dx, dy = rng.normal(0.0, s.beam_noise_xy, 2) if s.beam_noise_xy > 0 else (0.0, 0.0)
            turn = rng.normal(0.0, s.beam_noise_angle) if s.beam_noise_angle > 0 else 0.0
            x, y = x + dx, y + dy
        self._begin()
        for _ in range(AIR_CYCLES):  # held in the air, its joints brought to the pose
            self._trainer(_move(x, y, standing + AIR, turn))
            p = self._cycle_to(q)
            if np.abs(p.q - q * _DEG).max() < AIR_TOLERANCE:
                break
        self._trainer(_move(x, y, standing, turn))
        target = named_joint_angles(self.robot, pose.settle_joints or pose.joints)
        steps = round(pose.settle_time / self.cycle)
        limit = round(max(pose.max_time, pose.settle_time) / self.cycle)
        still = 0
        for k in range(limit):
            p = self._cycle_to(target)
            moving = np.linalg.norm(p.raw.torso_lin_vel) > 0.02 or np.linalg.norm(p.gyro) * _RAD > 0.1
            still = 0 if moving else still + 1
            if k + 1 >= steps and (not pose.until_still or still >= 5):
                break
        if pose.ready_joints:
            self._get_ready(named_joint_angles(self.robot, pose.ready_joints))
        self.step(np.zeros(len(self.robot.joints)))  # the motors at rest, as a snapshot's episode starts
        self._begin()
        self.last = self._perceive(self.last.raw, None, fresh=False)

    def _cycle_to(self, target: np.ndarray) -> Perception:
        return self.step(self.tracker(target, self.last.q * _RAD if self.last else target, self._sent))

    def _get_ready(self, target: np.ndarray) -> None:
        """FC Portugal's Get_Up state 0, as ``Simulator._get_ready``."""
        calm = 0
        for _ in range(READY_MAX_CYCLES):
            p = self.last
            reached = (np.abs(p.q - target * _DEG).max() < READY_TOLERANCE
                       and np.abs(self._sent * self.cycle * _DEG).max() < READY_TOLERANCE)
            calm = calm + 1 if reached and np.abs(p.gyro).max() < READY_CALM_GYRO else 0
            if calm >= READY_CALM_CYCLES:
                return
            self._cycle_to(target)

    # -- the ball -----------------------------------------------------------------------
    def place_ball(self, pos: tuple[float, float, float] | None,
                   vel: tuple[float, float, float] | None = None) -> Perception:
        """The trainer puts the ball at ``pos`` (None: out of play), at rest or moving at ``vel``; it is
        there from the next cycle, and known now."""
        where = BALL_AWAY + (F.BALL_RADIUS,) if pos is None else tuple(pos)
        v = (0.0, 0.0, 0.0) if vel is None else tuple(vel)
        self._trainer("(ball (pos {:.4f} {:.4f} {:.4f}) (vel {:.4f} {:.4f} {:.4f}))".format(*where, *v))
        self._ball_known = np.array(where, float)
        return self.refresh()

    @property
    def ball_radius(self) -> float:
        return F.BALL_RADIUS

    def ball_contacts(self) -> None:
        """Not measured: the server's perception has no contacts."""
        return None

    def roll_ball(self, stop_speed: float, max_cycles: int,
                  each: Callable[[np.ndarray, np.ndarray], None] | None = None) -> tuple[np.ndarray, int]:
        """The ball rolled on until it stops: the server steps on with the robot holding still."""
        k = 0
        for k in range(1, max_cycles + 1):
            p = self.step(np.zeros(len(self.robot.joints)))
            if each is not None:
                each(p.ball_pos, p.ball_vel)
            if float(np.linalg.norm(p.ball_vel)) < stop_speed:
                break
        return self.last.ball_pos.copy(), k

    @property
    def standing_head_height(self) -> float:
        return F.STANDING_HEAD_HEIGHT

    @property
    def in_flight_deg(self) -> np.ndarray:
        return self._sent * self.cycle * _DEG

    @property
    def deepest_penetration(self) -> float:
        return float(self.referee.deepest)

    def refresh(self) -> Perception:
        """The last perception again, with a ball just placed where it was put."""
        self.last = self._perceive(self.last.raw, None, fresh=False)
        return self.last

    # -- cycles --------------------------------------------------------------------------
    def step(self, speeds: np.ndarray | None, rng: np.random.Generator | None = None) -> Perception:
        """Send one speed command (rad/s, model order; None = keep the last) and run one cycle."""
        sent = self._sent if speeds is None else np.minimum(np.maximum(np.asarray(speeds, float), -self.max_speed),
                                                            self.max_speed)
        if rng is not None and self.server.noise_command > 0:
            sent = sent + rng.normal(0.0, self.server.noise_command, sent.shape)
        if self._frozen.any():  # the rule holds a fouled robot's joints where they froze
            q = self.last.raw.q
            newly = self._frozen & ~self._was_frozen
            self._hold[newly] = q[newly]
            hold = np.clip((self._hold - q) / self.cycle - self._sent, -self.max_speed, self.max_speed)
            sent = np.where(self._frozen, hold, sent)
        self._was_frozen = self._frozen.copy()
        commands = b"".join(b"(%s %.5f)" % (e, v) for e, v in zip(self._effectors, sent))
        data, messages = self._exchange(commands)
        self._sent = sent
        for m in messages:
            self._scene.feed(m)
        self._cycles += 1
        self.time = self._cycles * self.cycle
        raw = self._raw(data)
        fouls = self.referee.judge(self.time, raw.box_pos, raw.box_rot)
        self._frozen = self.referee.frozen(self.time)
        self.last = self._perceive(raw, rng, fresh=True, fouls=fouls)
        return self.last

    def step_targets(self, target: np.ndarray, rng: np.random.Generator | None = None) -> Perception:
        """One cycle towards target angles (rad) through the agent's ``TargetTracker``, from the joint
        angles as perceived and the command in flight."""
        return self.step(self.tracker(target, self.last.q * _RAD, self._sent), rng)

    # -- sensing -------------------------------------------------------------------------
    def _raw(self, data: bytes) -> RawState:
        q = np.full(len(self.robot.joints), np.nan)
        for name, value in _HJ.findall(data):
            k = self._index.get(name)
            if k is not None:
                q[k] = float(value)
        q *= _RAD
        truth = {name: rx.search(data) for name, rx in _TRUTH.items()}
        if truth[b"mypos"] is None:
            raise SimsparkDied("rcssserver3d's perception has no mypos: the build's vision settings are not "
                               "../shared/simspark's (patches/03), so the robot's place is unknown")
        head = np.array([float(v) for v in truth[b"mypos"].groups()])
        torso = self._scene.torso()
        if torso is None:
            raise SimsparkDied("rcssserver3d's monitor stream has no torso for this robot")
        rot = torso[:3, :3] @ _TO_RSG  # URDF torso axes -> world
        pos = torso[:3, 3].copy()
        ball = None
        if self.ball:
            seen = truth[b"ballpos"]
            ball = np.array([float(v) for v in seen.groups()]) if seen else np.full(3, np.nan)
        prev = self._prev
        qd = (q - prev[0]) / self.cycle if prev is not None else np.zeros_like(q)
        lin = (pos - prev[1]) / self.cycle if prev is not None else np.zeros(3)
        ball_vel = None
        if ball is not None:
            ball_vel = (ball - prev[2]) / self.cycle if prev is not None and prev[2] is not None else np.zeros(3)
        self._prev = (q, pos, ball)
        gyro = np.array([float(v) for v in _VEC[b"GYR"].search(data).groups()])
        self._sensed = (gyro, np.array([float(v) for v in _VEC[b"ACC"].search(data).groups()]))
        ang = rot @ (_TO_RSG.T @ gyro) * _RAD  # the torso's (x right, y forward) -> world, rad/s
        poses = body_poses(self.robot, np.nan_to_num(q))
        t0 = poses[self._torso_name][0]
        box_pos = np.array([pos + rot @ (poses[n][0] - t0) for n in self.box_names])
        box_rot = np.array([rot @ poses[n][1] for n in self.box_names])
        frp = {FEET[n]: (np.array(v[:3], float), np.array(v[3:], float))
               for n, *v in ((m[0], *map(float, m[1:])) for m in _FRP.findall(data)) if n in FEET}

        def contacts():
            low = min(box_corners(size, c, r)[:, 2].min() for size, c, r in zip(self._box_size, box_pos, box_rot))
            return {k: (_TO_RSG.T @ c, _TO_RSG.T @ f) for k, (c, f) in frp.items()}, float(low)

        def touching() -> bool:
            return bool(frp) or contacts()[1] < GROUND

        speed = float(np.linalg.norm(lin))
        w, xyz = _quat(rot)
        return RawState(q=q, qd=qd, torso_pos=pos, torso_quat=np.append(xyz, w), torso_rot=rot, torso_lin_vel=lin,
                        torso_ang_vel=ang, box_pos=box_pos, box_rot=box_rot, head_pos=head, ball_pos=ball,
                        ball_vel=ball_vel, max_link_speed=speed, contacts=contacts, touching=touching)

    def _perceive(self, raw: RawState, rng: np.random.Generator | None, fresh: bool, fouls=None) -> Perception:
        if self._ball_known is not None and raw.ball_pos is not None:  # placed, not yet in a reply
            raw.ball_pos, raw.ball_vel = self._ball_known.copy(), np.zeros(3)
            if fresh:
                self._ball_known = None
                self._prev = (self._prev[0], self._prev[1], raw.ball_pos)
        if not fresh and self.last is not None:
            p = self.last
            return Perception(time=self.time, q=p.q, qd=p.qd, gyro=p.gyro, acc=p.acc, head_pos=raw.head_pos,
                              torso_pos=raw.torso_pos, torso_quat=raw.torso_quat, ball_pos=raw.ball_pos,
                              frozen=self._frozen, fouls=[], sim_failed=p.sim_failed, raw=raw, _frp=p._frp)
        q, qd = raw.q * _DEG, raw.qd * _DEG
        gyro, acc = self._sensed
        if rng is not None:
            q, gyro, acc = sensor_noise(self.server, rng, q, gyro, acc)
        failed = not (math.isfinite(q.sum()) and raw.max_link_speed <= self.server.blowup_speed)
        return Perception(time=self.time, q=q, qd=qd, gyro=gyro, acc=acc, head_pos=raw.head_pos,
                          torso_pos=raw.torso_pos, torso_quat=raw.torso_quat, ball_pos=raw.ball_pos,
                          frozen=self._frozen, fouls=fouls or [], sim_failed=bool(failed), raw=raw,
                          _frp=lambda: raw.foot_contacts)

    def close(self) -> None:
        if self._world is not None:
            server, agent, monitor = self._world
            self._world = None
            for end in (agent, monitor):
                end.close()
            server.close()


def _move(x: float, y: float, z: float, turn_deg: float) -> str:
    """The trainer's move of the robot: its torso to (x, y, z), upright, facing +x turned by ``turn_deg``,
    at rest."""
    return f"(agent (unum 1) (team Left) (move {x:.4f} {y:.4f} {z:.4f} {turn_deg - 90.0:.4f}))"


def _quat(rot: np.ndarray) -> tuple[float, np.ndarray]:
    """(w, xyz) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1.0 + rot[0, 0] + rot[1, 1] + rot[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1.0 + rot[0, 0] - rot[1, 1] - rot[2, 2])) / 2, rot[2, 1] - rot[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - rot[0, 0] + rot[1, 1] - rot[2, 2])) / 2, rot[0, 2] - rot[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - rot[0, 0] - rot[1, 1] + rot[2, 2])) / 2, rot[1, 0] - rot[0, 1])
    return w, np.array([x, y, z])
