"""The league's 2026 physics in process: rcsssmj's own simulation, stepped without its server.

``rcssservermj`` is a thread per connection around ``SoccerSimulation``; this module drives the
same ``SoccerSimulation`` (the same world, field, rules, referee and robot MJCF, MuJoCo 3.5.0, 4
substeps, the PD law of its actuators, its perceptions) in one thread, with the server's own
parsers for agent actions and monitor commands and its own perception encoder, in the order of
the server's default (parallel) update loop. So a command stream gives here what it gives on the
server, without sockets, threads or sync waits (``tests/sim/test_league_conformance.py``).

``LeanLeague`` steps that same world without what does not move it (perception text, action
parsing, vision, audio, referee): numbers in and out, for searches.

It imports ``rcsssmj``, so it runs in the league's interpreter (``.venv/league``): nao-lab's own
interpreter has MuJoCo 4.0.0. Run as a file (it imports nothing of nao-lab), it is that child's
program (``serve``): frames on stdin (4-byte big-endian length, a tag byte, the message), replies
on stdout framed as the server frames them. ``nao_lab.sim.league_link`` starts and speaks to it.
Only numpy, mujoco and rcsssmj are imported.
"""

from __future__ import annotations

import json
import logging
import os
import statistics
import struct
import sys
import time
from dataclasses import dataclass

import mujoco
import numpy as np
from rcsssmj.games.soccer.game_phase import GamePhase
from rcsssmj.games.soccer.server.soccer_action_parser import SoccerActionParser
from rcsssmj.games.soccer.server.soccer_command_parser import SoccerCommandParser
from rcsssmj.games.soccer.sim.soccer_referee import SoccerReferee
from rcsssmj.games.soccer.sim.soccer_sim import SoccerSimulation
from rcsssmj.games.soccer.soccer_fields import create_soccer_field
from rcsssmj.games.soccer.soccer_rules import SoccerRuleBooks, create_soccer_rule_book
from rcsssmj.server.perception_encoder import DefaultPerceptionEncoder

AGENT, MONITOR, LEAN, LEAN_POSES, COMMAND, RESET, BATCH = b"A", b"M", b"L", b"P", b"C", b"R", b"B"  # the tag byte of a frame to the child
FEET = ("lfoot", "rfoot")  # the MJCF's foot markers (<prefix><foot>-vismarker), nao-lab's foot names
# the lean world's truths beyond the server's perception (a kick's): the ball's velocity (m/s,
# world), the feet bodies' positions and quaternions (w x y z, FEET order), the ball's contacts
TRUTH = [["ball_vel", 3], ["feet_pos", 6], ["feet_quat", 8], ["ball_touch", 3],
         ["ball_seen", 3]]  # the agent's sight of the ball (m, deg, deg), the server's text's: NaN here (no vision)


@dataclass(frozen=True)
class _Joining:
    """What ``add_players`` reads of a joining agent (the server passes its RemoteSoccerAgent)."""

    model_name: str
    team_name: str
    player_no: int


class InProcessLeague:
    """One league world with one agent, stepped as ``rcssservermj --sync`` steps it."""

    def __init__(self) -> None:
        # the server's defaults (rcsssmj.__main__): the default rule book, its field, phase 0
        rules = create_soccer_rule_book(SoccerRuleBooks.SSIM.value)
        self.sim = SoccerSimulation(field=create_soccer_field(rules.default_field_version.value), rules=rules,
                                    referee=SoccerReferee(), initial_game_phase=GamePhase.from_value(0))
        if not self.sim.init():
            raise RuntimeError("rcsssmj could not build its world")
        self.actions, self.commands = SoccerActionParser(), SoccerCommandParser()
        self.encoder = DefaultPerceptionEncoder()
        self.joining: _Joining | None = None
        self.agent = None
        # the server steps its world before anyone joins (and a robot joining an unstepped world
        # crashes rcsssmj 0.2.1's audio engine): one step here
        self.sim.step([])

    def join(self, init: bytes) -> None:
        request = self.actions.parse_init(init)
        if request is None:
            raise ValueError(f"not an init message: {init[:60]!r}")
        self.joining = _Joining(request.model_name, request.team_name, request.player_no)

    def cycle(self, action: bytes | None, monitor: list[bytes]) -> bytes:
        """One cycle of the server's loop: the agent's reply to the last perception (None on the
        cycle it joins, as the server collects none then) and the monitor's commands in, this
        cycle's perception out."""
        active = self.agent is not None
        if not active and self.joining is not None:
            self.agent = self.sim.add_players([self.joining])[0]
            if self.agent is None:
                raise ValueError(f"the league refused the agent {self.joining}")
        self.sim.generate_perceptions()
        if active:
            self.agent.set_actions(self.actions.parse_action(action or b"", self.agent.agent_id.prefix))
        out = self.encoder.encode(self.agent.perceptions) if self.agent is not None else b""
        commands = []
        for text in monitor:
            commands.extend(self.commands.parse(text))
        self.sim.step(commands)
        return out or b"(syn)"


_UNSEEN = [float("nan")] * 3  # the lean world has no vision: no sight of the ball


class LeanLeague:
    """The same world stepped without what does not move it: no perception strings, no action
    parsing, no vision, audio or referee. Each cycle the server's actuation (``ctrl_motor``: the
    command's targets and gains written into the ``_pos``/``_vel``/``_tau`` actuators) and its
    4-substep ``mj_step``, then monitor commands as its post-step applies them; the perception
    is the sensors the server reads, truncated as it truncates them, as numbers. Its physics is
    the server's while the server's referee does nothing (fouls and out-of-field balls are for
    the server itself to judge: ``tests/sim/test_league_conformance.py``)."""

    def __init__(self, init: bytes, poses: bool = False) -> None:
        self.world = InProcessLeague()
        self.world.join(init)
        sim = self.world.sim
        agent = self.world.agent = sim.add_players([self.world.joining])[0]
        if agent is None:
            raise ValueError(f"the league refused the agent {self.world.joining}")
        self.model, self.data, self.substeps = sim.mj_model, sim.mj_data, sim.n_substeps
        prefix = agent.agent_id.prefix
        kinds = {mujoco.mjtSensor.mjSENS_JOINTPOS: "q", mujoco.mjtSensor.mjSENS_JOINTVEL: "qd",
                 mujoco.mjtSensor.mjSENS_GYRO: "gyro", mujoco.mjtSensor.mjSENS_ACCELEROMETER: "acc",
                 mujoco.mjtSensor.mjSENS_FRAMEQUAT: "quat", mujoco.mjtSensor.mjSENS_FRAMEPOS: "pos"}
        found: dict[str, list] = {k: [] for k in kinds.values()}
        self.joints: list[str] = []
        for spec in agent.spec.sensors:  # the server's order: the perception's
            kind = kinds.get(spec.type)
            if kind is None:
                continue
            sensor = self.model.sensor(spec.name)
            found[kind].extend(range(sensor.adr[0], sensor.adr[0] + sensor.dim[0]))
            if kind == "q":
                self.joints.append(spec.name[len(prefix):])
        self.index = {k: np.array(v, dtype=np.int64) for k, v in found.items()}
        # the readings in one gather, each as the server truncates it: degrees (the ones it turns),
        # then toward zero at 0.01 (angles, speeds, gyro, accelerometer) or 0.001 (torso pose); the
        # same float operations in the same order as rcsssmj's trunc2_vec(np.degrees(x)) and
        # trunc3_vec, so the same numbers (tests/sim/test_league_conformance.py)
        kinds_out = ("q", "qd", "gyro", "acc", "quat", "pos")
        self._sensed = np.concatenate([self.index[k] for k in kinds_out])
        self._to_deg = np.concatenate([np.full(len(self.index[k]), 180.0 / np.pi if k in ("q", "qd", "gyro") else 1.0)
                                       for k in kinds_out])
        self._step = np.concatenate([np.full(len(self.index[k]), 1000.0 if k in ("quat", "pos") else 100.0)
                                     for k in kinds_out])
        self.effectors = [self.effector_of(name) for name in self.joints]
        ids = lambda suffix: np.array([self.model.actuator(prefix + e + suffix).id for e in self.effectors])  # noqa: E731
        self.tau_ids, self.pos_ids, self.vel_ids = ids("_tau"), ids("_pos"), ids("_vel")
        ball = self.data.joint(sim.ball.root_joint_name)
        self.ball, self.ball_vel = ball.qpos, ball.qvel  # views: the centre then its quaternion; world velocity then spin
        ball_body = self.model.jnt_bodyid[ball.id]
        self.ball_geom = self.model.geom_bodyid == ball_body
        self.ball_radius = float(max(self.model.geom_size[self.ball_geom][:, 0]))
        # the feet: the bodies carrying the MJCF's own foot markers (a kick's feet, nao-lab's lfoot/rfoot)
        self.feet = np.array([self.model.site_bodyid[self.model.site(f"{prefix}{f}-vismarker").id] for f in FEET],
                             dtype=np.int64)
        # every body of the robot, the MJCF's order, when asked for (a recorder draws them): their
        # world poses as MuJoCo's last forward pass left them (with the sensors)
        self.bodies = [self.model.body(i).name[len(prefix):] for i in range(self.model.nbody)
                       if self.model.body(i).name.startswith(prefix)] if poses else []
        self.body_ids = np.array([self.model.body(prefix + b).id for b in self.bodies], dtype=np.int64)
        # the robot's own geoms: a contact between two of them is a self-collision, which the
        # server's referee (0.2.1) does not judge and nao-lab reports
        names = [self.model.body(self.model.geom_bodyid[g]).name for g in range(self.model.ngeom)]
        self.own_geom = np.array([n.startswith(prefix) for n in names], dtype=bool)
        self.geom_foot = np.full(self.model.ngeom, -1, dtype=np.int64)  # which of FEET a geom belongs to (-1: none)
        for k, body in enumerate(self.feet):
            self.geom_foot[self.model.geom_bodyid == body] = k
        self.pending: list[bytes] = []  # monitor commands for the end of this cycle
        self._gains_set = None  # the (kp, kd) rows the actuators hold now (None: the model's own)
        self.first = self.perceive()  # the cycle it joins in, as on the server: perceived, stepped, no command
        sim.step([])
        # the world as it stands now, restored by ``reset``: every trial starts in a world as fresh
        # as a new server's (MuJoCo's warm starts and the gains a command left would carry one
        # trial's history into the next)
        self._fresh = mujoco.MjData(self.model)
        mujoco.mj_copyData(self._fresh, self.model, self.data)
        self._gains = (self.model.actuator_gainprm.copy(), self.model.actuator_biasprm.copy())

    def reset(self):
        """Back to the world as it was when the robot joined; its first perception again."""
        mujoco.mj_copyData(self.data, self.model, self._fresh)
        self.model.actuator_gainprm[:], self.model.actuator_biasprm[:] = self._gains
        self._gains_set = None
        self.pending = []
        return self.first

    def cycle(self, command):
        """One cycle of the server's loop: this cycle's perception (before the step), then the
        step with ``command``, the reply to the perception before (None: none)."""
        out = self.perceive()
        self.act(command)
        return out

    @staticmethod
    def effector_of(perceptor: str) -> str:
        """``q_llj4`` -> ``lle4``: the league's names (the perceptor's j is the effector's e)."""
        name = perceptor[2:] if perceptor.startswith("q_") else perceptor
        return name.replace("j", "e", 1)

    def layout(self) -> dict:
        n = len(self.joints)
        return {"joints": self.joints, "effectors": self.effectors,
                "fields": [["time", 1], ["q", n], ["qd", n], ["gyro", 3], ["acc", 3], ["quat", 4], ["pos", 3],
                           ["ball", 3],  # the ball's centre: ground truth (the server's agents see it only by vision)
                           ["self", 3]]  # the deepest self-contact's penetration (m), the self-contacts' and the ground's count
                + TRUTH + ([["body_pos", 3 * len(self.bodies)], ["body_quat", 4 * len(self.bodies)]] if self.bodies else []),
                "bodies": self.bodies, "ball_radius": self.ball_radius}

    def perceive(self):
        """The perception the server would print now, as float64: time, joint angles (deg) and
        speeds (deg/s), gyro (deg/s), accelerometer (m/s^2), torso quaternion (w x y z), position;
        then the ball's centre (m, not rounded: a trainer's truth, no perception), the contacts
        (``contacts``) and the other truths (``TRUTH``)."""
        data = self.data
        readings = np.trunc(data.sensordata[self._sensed] * self._to_deg * self._step) / self._step
        own, touch = self.contacts()
        parts = [[int(data.time * 100) / 100.0], readings, self.ball[:3], own, self.ball_vel[:3],
                 data.xpos[self.feet].ravel(), data.xquat[self.feet].ravel(), touch, _UNSEEN]
        if self.bodies:
            parts += [data.xpos[self.body_ids].ravel(), data.xquat[self.body_ids].ravel()]
        return np.concatenate(parts)

    def contacts(self) -> tuple[list[float], list[float]]:
        """After the last step, in one pass over MuJoCo's contacts: [the deepest penetration (m,
        >= 0) among contacts between two of the robot's own geoms, how many there are, how many
        contacts the robot has with anything but the ball (the ground)], and the ball's contacts
        [with the left foot, with the right foot (``FEET``), with the rest of the robot]."""
        n = self.data.ncon
        if n == 0:
            return [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
        c = self.data.contact
        g1, g2 = c.geom1[:n], c.geom2[:n]
        first, second = self.own_geom[g1], self.own_geom[g2]
        b1, b2 = self.ball_geom[g1], self.ball_geom[g2]
        own = first & second
        deepest = float(max(0.0, -c.dist[:n][own].min())) if own.any() else 0.0
        robot_ball = (b1 & second) | (b2 & first)
        touch = [0.0, 0.0, 0.0]
        if robot_ball.any():
            foot = self.geom_foot[np.where(b1, g2, g1)[robot_ball]]  # -1: the rest of the robot
            touch = [float(np.count_nonzero(foot == 0)), float(np.count_nonzero(foot == 1)),
                     float(np.count_nonzero(foot < 0))]
        ground = (first ^ second) & ~(b1 | b2)
        return [deepest, float(own.sum()), float(ground.sum())], touch

    def act(self, command) -> None:
        """One cycle's command, (5, joints) float64: target angle and speed (deg), kp, kd, torque,
        as the server would parse them from text; then the step and the monitor's commands."""
        model, data = self.model, self.data
        if command is not None:
            q, dq, kp, kd, tau = command
            data.ctrl[self.tau_ids] = tau
            data.ctrl[self.pos_ids] = np.radians(q)
            data.ctrl[self.vel_ids] = np.radians(dq)
            gains = command[2:4]
            if self._gains_set is None or not np.array_equal(gains, self._gains_set):  # a behaviour keeps its gains
                model.actuator_gainprm[self.pos_ids, 0] = kp
                model.actuator_biasprm[self.pos_ids, 1] = -kp
                model.actuator_gainprm[self.vel_ids, 0] = kd
                model.actuator_biasprm[self.vel_ids, 2] = -kd
                self._gains_set = gains.copy()
        mujoco.mj_step(model, data, self.substeps)
        for text in self.pending:
            for c in self.world.commands.parse(text):
                c.perform(self.world.sim)
        self.pending = []


def _read(stream, n: int) -> bytes:
    data = stream.read(n)
    if len(data) < n:
        raise EOFError
    return data


def serve(inp=None, out=None) -> None:
    """The child's loop. Its first frame says how it is spoken to: ``A`` an init message, then
    the server's own messages (``InProcessLeague``: each later ``A`` frame ends a cycle and a
    perception goes back); ``L`` an init message, then numbers (``LeanLeague``: a JSON layout
    goes back, then the first perception as float64, and each ``C`` frame of (5, joints) float64
    commands ends a cycle with the next; a ``B`` frame of k such commands runs k cycles and sends
    their k perceptions in one frame). ``M`` frames are monitor commands in either."""
    logging.disable(logging.CRITICAL)  # rcsssmj logs each join and command: the parent reads only frames
    inp = inp or sys.stdin.buffer
    if out is None:
        # MuJoCo prints its warnings on fd 1 from C: frames go out on a copy of it, and fd 1 to stderr
        out = os.fdopen(os.dup(1), "wb")
        os.dup2(2, 1)

    def send(reply: bytes) -> None:
        out.write(struct.pack(">I", len(reply)) + reply)
        out.flush()

    def frames():
        while True:
            size, = struct.unpack(">I", _read(inp, 4))
            body = _read(inp, size)
            yield body[:1], body[1:]

    incoming = frames()
    monitor: list[bytes] = []
    try:
        tag, msg = next(incoming)
        while tag == MONITOR:  # commands before the robot joins wait for its first cycle
            monitor.append(msg)
            tag, msg = next(incoming)
        if tag in (LEAN, LEAN_POSES):
            lean = LeanLeague(msg, poses=tag == LEAN_POSES)
            send(json.dumps(lean.layout()).encode())
            lean.pending = monitor
            send(lean.first.tobytes())
            n = len(lean.joints)
            for tag, msg in incoming:
                if tag == MONITOR:
                    lean.pending.append(msg)
                elif tag == COMMAND:
                    send(lean.cycle(np.frombuffer(msg, dtype=np.float64).reshape(5, n)).tobytes())
                elif tag == BATCH:  # k cycles' commands at once, their k perceptions in one frame back
                    commands = np.frombuffer(msg, dtype=np.float64).reshape(-1, 5, n)
                    send(b"".join(lean.cycle(c).tobytes() for c in commands))
                elif tag == RESET:
                    send(lean.reset().tobytes())
                else:
                    raise ValueError(f"frame {tag!r} to a lean world")
        world = InProcessLeague()
        world.join(msg)
        send(world.cycle(None, monitor))
        monitor = []
        for tag, msg in incoming:
            if tag == MONITOR:
                monitor.append(msg)
                continue
            send(world.cycle(msg, monitor))
            monitor = []
    except EOFError:
        return


def bench(cycles: int, commands: bytes, place: list[bytes], rounds: int = 3) -> dict:
    """Cycles per second of this world under one command per cycle (``commands``, after the
    monitor's ``place``): rcsssmj's loop (``InProcessLeague``), the lean one (``LeanLeague``,
    the same command as numbers), and MuJoCo's bare ``mj_step`` of 4 substeps on the lean
    world's compiled model and data, the robot standing as in the lean loop (the limit: no
    perceptions, no actuation, no referee). Medians of ``rounds`` interleaved rounds."""
    logging.disable(logging.CRITICAL)
    init = b"(init T1 naolab 1)"
    world = InProcessLeague()
    world.join(init)
    world.cycle(None, [])
    world.cycle(commands, place)
    lean = LeanLeague(init)
    effector = {e: k for k, e in enumerate(lean.effectors)}
    command = np.zeros((5, len(lean.effectors)))
    for item in commands.decode().strip("()").split(")("):  # (<effector> q dq kp kd tau) ...
        name, *values = item.split()
        command[:, effector[name]] = [float(v) for v in values]
    lean.pending = list(place)
    lean.cycle(command)

    def rate(step) -> float:
        start = time.perf_counter()
        for _ in range(cycles):
            step()
        return cycles / (time.perf_counter() - start)

    out: dict[str, list[float]] = {"loop_cycles_per_s": [], "lean_loop_cycles_per_s": [], "bare_mj_step_cycles_per_s": []}
    for _ in range(rounds):
        out["loop_cycles_per_s"].append(rate(lambda: world.cycle(commands, [])))
        out["lean_loop_cycles_per_s"].append(rate(lambda: lean.cycle(command)))
        out["bare_mj_step_cycles_per_s"].append(rate(lambda: mujoco.mj_step(lean.model, lean.data, lean.substeps)))
    result = {k: statistics.median(v) for k, v in out.items()}
    result["mujoco"] = mujoco.__version__
    at, z = 0, None  # where the torso's height sits in a perception: the layout's "pos" field, its third
    for name, size in lean.layout()["fields"]:
        if name == "pos":
            z = at + 2
        at += size
    result["standing"] = bool(lean.perceive()[z] > 0.6)
    return result


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--bench":  # --bench CYCLES COMMANDS PLACE...
        print(json.dumps(bench(int(sys.argv[2]), sys.argv[3].encode(), [a.encode() for a in sys.argv[4:]])))
    else:
        serve()
