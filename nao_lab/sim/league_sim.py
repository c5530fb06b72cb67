"""A league 2026 robot (T1, K1) as the simulator every task drives: the league's engine.

``LeagueSimulator`` has ``Simulator``'s face (``reset(pose, rng)``, ``step_targets(q, rng)``,
``last``, ``cycle``) over one of the league's worlds (``nao_lab.sim.league_link``): ``lean``, the
server's physics in the league's own interpreter without its text; ``in_process``, rcsssmj's own
loop; ``server``, a real ``rcssservermj`` started for it. So the get-up's one definition
(``nao_lab.tasks.getup``) plays a T1 as it plays a NAO, and the league's server judges it.

What differs from the NAO's emulated server, and why:

- A command is the server's PD law, ``tau = kp (q* - q) + kd (0 - dq)``, per joint: each cycle's
  targets with the gains of ``LeagueWorldSettings`` (the legs', the rest's), recorded in every
  behaviour file made with them. There is no speed cap, so nothing is in flight.
- Starts are the monitor's placements (``league_play.placement``): standing in a stance, or
  lying on the back or front, dropped from 30 cm and held limp ``settle`` s: the fall a get-up
  starts from. Beam noise (``server.beam_noise_*``) moves and turns the placement.
- The perception is the server's (deg, deg/s, its frame), with the server settings' Gaussian
  joint, gyro and accelerometer noise; the head's point is the torso's pose and the head
  joints' angles through the MJCF's chain (``LeagueRobotSpec.head_offset``), so every world
  gives the same number. The ground is touched when the lean world has a contact between the
  robot and anything else; the server reports no contacts, so there the accelerometer's free
  fall says it (which a spinning robot's torso does not read: a cruder test).
- A kick's ball (``ball=True``) is placed by the monitor. On the lean world its centre, velocity
  and contacts, and the feet's poses, are MuJoCo's truth; the server's text tells an agent none of
  them, so there the ball is what the agent's vision sees (every second cycle, in view; its speed
  from two sights in a row, unknown otherwise), the feet come from the joints through the MJCF's
  chain, and ``ball_contacts()`` is None: not measured.
- The server's referee judges no self-collision in 0.2.1, and its robots' limbs collide (MuJoCo
  contacts between the robot's own geoms): the lean world reports each cycle's deepest one, and an
  episode's deepest is its ``deepest_penetration`` (``penetration_max_mm`` among the get-up's
  figures); no foul is counted from it (the league has no such rule now). The server's text
  has no contacts: there it is NaN, "not measured".
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from nao_lab.errors import NaoLabError
from nao_lab.robot.facts import CYCLE
from nao_lab.robot.league_robots import LeagueRobotSpec, quat_matrix
from nao_lab.sim import league_play
from nao_lab.sim.league_link import InProcessLink, Layout, LeanLink, ServerLink
from nao_lab.sim.poses import LEAGUE_STARTS
from nao_lab.sim.league_settings import LeagueWorld, LeagueWorldSettings
from nao_lab.sim.simulator import Perception, ServerSettings, sensor_noise

FREE_FALL = 2.0  # m/s^2: a specific force below this is a robot in the air (1 g at rest, ~0 falling): the server's test
STAND_SETTLE = 2.0  # s the ready stance is held, once per world, to read the standing head height


LINKS = {LeagueWorld.lean: LeanLink, LeagueWorld.in_process: InProcessLink, LeagueWorld.server: ServerLink}


class _Raw:
    """What tasks read of a league perception beyond the sensors (``Perception.raw``), and with
    ``poses`` every body's world position and quaternion (w x y z, the MJCF's body order)."""

    def __init__(self, torso_rot: np.ndarray, touching: bool, body_pos=None, body_quat=None) -> None:
        self.torso_rot, self._touching = torso_rot, touching
        self.body_pos, self.body_quat = body_pos, body_quat
        self.ball_vel = None
        self.box_pos = self.box_rot = None  # a kick's: the feet's boxes (``LeagueSimulator.box_names``)

    def touching(self) -> bool:
        return self._touching


class LeagueSimulator:
    """One league robot in one league world (started on the first reset, kept across episodes)."""

    def __init__(self, robot: LeagueRobotSpec, settings: LeagueWorldSettings, server: ServerSettings,
                 ball: bool = False) -> None:
        self.robot, self.settings, self.server = robot, settings, server
        self.ball = ball
        self.box_names = robot.feet  # the boxes a kick places its ball clear of and measures the foot from
        self._foot_box = np.array([robot.foot_boxes[f].pos for f in robot.feet])
        self.cycle = CYCLE
        self.layout = Layout.of(robot)
        self._text = settings.world != LeagueWorld.lean
        n = len(robot.joints)
        self._command = np.zeros((5, n))  # q deg, dq, kp, kd, tau: the layout's order is the robot's
        self._legs = np.array([j.perceptor[1] == "l" for j in robot.joints])
        self._ahead: deque = deque()  # (targets sent, perception) of cycles the lean world stepped ahead
        self.use_gains({})
        self._lo = np.array([j.range_deg[0] for j in robot.joints])
        self._hi = np.array([j.range_deg[1] for j in robot.joints])
        self._stances = {name: league_play.stance(robot, self.layout, name) for name in ("zero", "ready", "limp")}
        s = self.layout.slices
        self._ball = s["ball"].start
        self._self = s["self"].start  # the lean world's self-contact: depth (m), count
        self._deepest = 0.0
        self._s = (s["time"].start, s["q"], s["qd"], s["gyro"], s["acc"], s["quat"], s["pos"])
        self._truth = (s["ball"], s["ball_vel"], s["feet_pos"], s["feet_quat"], s["ball_touch"])
        self._seen = s["ball_seen"]
        self._sighting: tuple[int, np.ndarray] | None = None  # the server's text: (cycle, centre) of the last sight of the ball
        self._ball_at = np.full(3, np.nan)  # there: where the ball was last known to be (placed or seen)
        self._vel = np.full(3, np.nan)  # there: its velocity from the last two sights
        self._held = self._stances["ready"]  # the command the reset held: what a ball's placement holds
        self._touch = np.zeros(3)  # the ball's contacts after the last cycle: lfoot, rfoot, the rest
        self.link = None
        self.last: Perception | None = None
        self.time, self._cycles = 0.0, 0
        self.standing_head_height: float | None = None  # m, the ready stance's (read when the world starts)
        self._bodies: tuple[slice, slice] | None = None  # where the bodies' poses sit (settings.poses)

    # -- the world ----------------------------------------------------------------------
    def _perceive(self) -> np.ndarray:
        got = self.link.perceive()
        return self.layout.perception(got) if self._text else got

    def _hold(self, command: np.ndarray, cycles: int) -> np.ndarray:
        """``cycles`` cycles of one command (a settle): the last perception. The lean world steps
        them in one exchange."""
        if not self._text:
            return self.link.act_many(np.repeat(command[None], cycles, axis=0))[-1]
        vec = None
        for _ in range(cycles):
            self._act(command)
            vec = self._perceive()
        return vec

    def _act(self, command: np.ndarray) -> None:
        self.link.act(self.layout.commands(command) if self._text else command)

    def _start(self) -> None:
        world = self.settings.world
        self.link = LeanLink(self.robot.name, poses=True) if self.settings.poses and world == LeagueWorld.lean \
            else LINKS[world](self.robot.name)
        if self.settings.poses:
            layout = self.link.layout
            self._bodies = (layout.slices["body_pos"], layout.slices["body_quat"])
        self._perceive()
        # the standing head height a get-up is judged against (task.standing_height: null)
        self.link.monitor(league_play.placement(self.robot))
        vec = self._hold(self._stances["ready"], round(STAND_SETTLE / CYCLE))
        self.standing_head_height = float(self._perception(vec, None).head_pos[2])

    def _fresh(self) -> None:
        """The lean world as new, so a trial does not depend on the ones before it (a search's
        fitness repeats); the server's world runs on (``ServerLink.reset``)."""
        if self.link is None:
            self._start()  # which plays the stand: the world is no longer fresh
        if self.link.reset():  # the lean world restored (its first perception follows); the others run on
            self._perceive()

    # -- episodes -----------------------------------------------------------------------
    def reset(self, pose: str, rng: np.random.Generator | None = None) -> Perception:
        if pose not in LEAGUE_STARTS:
            raise NaoLabError(f"start pose {pose!r}: a league robot starts from {', '.join(LEAGUE_STARTS)}")
        self._ahead.clear()  # an episode that ended inside its lookahead: the rest is not this one's
        self._fresh()
        self.use_gains({})  # the settings' gains: the last episode's behaviour brought its own
        lying, stance = LEAGUE_STARTS[pose]
        s = self.server
        dx = dy = yaw = 0.0
        if rng is not None and s.beam_noise_xy > 0:
            dx, dy = (float(v) for v in rng.normal(0.0, s.beam_noise_xy, 2))
        if rng is not None and s.beam_noise_angle > 0:
            yaw = math.radians(float(rng.normal(0.0, s.beam_noise_angle)))
        self.link.monitor(league_play.placement(self.robot, lying, offset=(dx, dy, yaw)))
        self._held = self._stances[stance]
        vec = self._hold(self._held, max(2, round(self.settings.settle / CYCLE)))  # the placement shows after 2
        self.time, self._cycles = 0.0, 0
        self._deepest = 0.0  # the episode's (its start's lying contacts are not the behaviour's)
        self.last = self._perception(vec, rng)
        return self.last

    def use_gains(self, gains: dict[str, float]) -> None:
        """The PD gains the coming cycles send: ``gains`` (a behaviour's own, ``GAINS`` names) over
        the settings' (which every reset restores)."""
        s = self.settings
        g = {k: getattr(s, k) for k in s.GAINS}
        unknown = set(gains) - set(g)
        if unknown:
            raise ValueError(f"no such gain {sorted(unknown)[0]!r}: the league's are {', '.join(s.GAINS)}")
        g.update(gains)
        self._command[2] = np.where(self._legs, g["kp_legs"], g["kp_rest"])
        self._command[3] = np.where(self._legs, g["kd_legs"], g["kd_rest"])

    def _clip_into(self, target: np.ndarray, out: np.ndarray) -> None:
        """Targets (rad) as a command's degrees within the joints' ranges, written into ``out``."""
        np.minimum(np.maximum(np.degrees(target), self._lo), self._hi, out=out)

    def lookahead(self, targets: list[np.ndarray]) -> None:
        """The coming cycles' targets (rad), known in advance (a slot behaviour's slots): the lean
        world steps them now in one exchange, and the coming ``step_targets`` calls, given the same
        targets one by one, take their perceptions from it. Elsewhere nothing (the server's worlds
        run on: cycles stepped past an episode's end would be the next one's)."""
        if self._text or not targets:
            return
        commands = np.repeat(self._command[None], len(targets), axis=0)
        for k, target in enumerate(targets):
            self._clip_into(target, commands[k, 0])
        self._ahead.extend(zip(commands[:, 0], self.link.act_many(commands)))

    def step_targets(self, target: np.ndarray, rng: np.random.Generator | None = None) -> Perception:
        """One cycle holding target angles (rad, the robot's joint order) by the PD gains."""
        command = self._command  # its targets row rewritten in place: the link sends it at once
        self._clip_into(target, command[0])
        if self._ahead:  # stepped already (``lookahead``): the same targets, or the world went elsewhere
            sent, vec = self._ahead.popleft()
            if not np.array_equal(sent, command[0]):
                raise RuntimeError("step_targets: these are not the targets the lookahead stepped")
        else:
            self._act(command)
            vec = self._perceive()
        self._cycles += 1
        self.time = self._cycles * CYCLE
        self._deepest = max(self._deepest, vec[self._self])  # NaN from the server's text: not measured
        self.last = self._perception(vec, rng)
        return self.last

    # -- the ball (a kick's: the lean world's truth) -------------------------------------
    @property
    def ball_radius(self) -> float:
        """m, the world's ball (the installed server's MJCF: its text does not say it)."""
        return self.robot.ball_radius

    def place_ball(self, pos: tuple[float, float, float], vel: tuple[float, float, float] | None = None) -> Perception:
        """The monitor's ``(ball (pos ...) (vel ...))`` between episodes' cycles: the reset's stance
        held the 2 cycles the placement takes to show (its clock does not run)."""
        v = vel or (0.0, 0.0, 0.0)
        self.link.monitor(("(ball (pos %r %r %r) (vel %r %r %r))" % (*map(float, pos), *map(float, v))).encode())
        self.last = self._perception(self._hold(self._held, 2), None)
        if self._text:  # placed here (the monitor places exactly); what was seen meanwhile is the ball before it
            self._ball_at, self._sighting, self._vel = np.array(pos, float), None, np.full(3, np.nan)
            self.last.ball_pos, self.last.raw.ball_vel = self._ball_at.copy(), self._vel.copy()
        return self.last

    def ball_contacts(self) -> tuple[str, ...] | None:
        """The robot's parts touching the ball after the last cycle: its feet by name, ``body`` for
        the rest; None where the world is the server's text, which reports no contacts."""
        if self._text:
            return None
        touch = self._touch
        return tuple(name for name, n in zip(self.robot.feet + ("body",), touch) if n > 0)

    def _ball_seen(self, vec: np.ndarray, q: np.ndarray, pos: np.ndarray, rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The server's text: the ball's centre from the agent's vision (every second cycle, while
        in view; else where it was last placed or seen) and its velocity from the last two sights
        (NaN unless it was seen two sights in a row: unknown, so never taken for stopped)."""
        d, az, el = vec[self._seen]
        vel = np.full(3, np.nan)
        if not math.isnan(d):
            cam, cam_rot = self.robot.camera_pose(q)
            a, e = math.radians(az), math.radians(el)
            local = d * np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
            at = pos + rot @ (cam + cam_rot @ local)
            if self._sighting is not None and 0 < self._cycles - self._sighting[0] <= 2:
                vel = (at - self._sighting[1]) / ((self._cycles - self._sighting[0]) * CYCLE)
            self._sighting = (self._cycles, at)
            self._ball_at = at
        elif self._sighting is not None and self._cycles - self._sighting[0] < 2:
            return self._ball_at.copy(), self._vel  # between two sights: the last one's
        self._vel = vel
        return self._ball_at.copy(), vel

    def step(self, speeds, rng=None) -> Perception:
        raise NaoLabError("a league robot takes joint targets (the server's PD law), not speeds: "
                          "env action_mode=targets or targets_all")

    @property
    def in_flight_deg(self) -> np.ndarray:
        """Nothing is in flight: the server's PD law takes each cycle's targets as they come."""
        return np.zeros(len(self.robot.joints))

    @property
    def deepest_penetration(self) -> float:
        """m: this episode's deepest contact between two of the robot's own bodies (the lean
        world's MuJoCo contacts; NaN where the world is the server's text, which reports none)."""
        return float(self._deepest) if not self._text else math.nan

    def refresh(self) -> Perception:
        return self.last

    def close(self) -> None:
        if self.link is not None:
            self.link.close()
            self.link = None

    # -- sensing ------------------------------------------------------------------------
    def _perception(self, vec: np.ndarray, rng: np.random.Generator | None) -> Perception:
        _, sq, sqd, sg, sa, squat, spos = self._s
        q, qd = vec[sq].copy(), vec[sqd].copy()
        gyro, acc = vec[sg].copy(), vec[sa].copy()
        w, x, y, z = vec[squat]
        pos = vec[spos].copy()
        rot = quat_matrix((w, x, y, z))
        head = pos + rot @ self.robot.head_offset(q)
        # the ball's slot is the lean world's truth, absent from the server's text (NaN there)
        failed = not (np.isfinite(vec[: self._ball]).all() and np.abs(pos).max() < 1e3)
        ground = vec[self._self + 2]  # the lean world's contacts with the ground (NaN from the server's text)
        touching = bool(ground > 0) if not math.isnan(ground) else bool(np.linalg.norm(acc) >= FREE_FALL)
        if rng is not None:
            q, gyro, acc = sensor_noise(self.server, rng, q, gyro, acc)
        raw = _Raw(rot, touching, *((vec[b].reshape(-1, k) for b, k in zip(self._bodies, (3, 4))) if self._bodies else ()))
        ball = None
        if self.ball and self._text:  # the server's text: the ball as the agent sees it, the feet by kinematics, no contacts
            ball, raw.ball_vel = self._ball_seen(vec, vec[sq], pos, rot)  # the joints' true angles: the server's camera
            feet = [self.robot.foot_box_pose(f, vec[sq]) for f in self.box_names]
            raw.box_pos = np.array([pos + rot @ p for p, _ in feet])
            raw.box_rot = np.array([rot @ r for _, r in feet])
        elif self.ball:
            sb, sv, sf, sfq, st = self._truth
            ball, raw.ball_vel = vec[sb].copy(), vec[sv].copy()
            feet, quats = vec[sf].reshape(-1, 3), vec[sfq].reshape(-1, 4)
            raw.box_rot = np.array([quat_matrix(fq) for fq in quats])
            raw.box_pos = feet + np.einsum("kij,kj->ki", raw.box_rot, self._foot_box)  # the boxes' centres
            self._touch = vec[st]
        return Perception(time=self.time, q=q, qd=qd, gyro=gyro, acc=acc, head_pos=head, torso_pos=pos,
                          torso_quat=np.array([x, y, z, w]), ball_pos=ball,
                          frozen=np.zeros(len(q), bool), sim_failed=bool(failed), raw=raw)
