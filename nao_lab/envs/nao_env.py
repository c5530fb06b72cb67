"""The NAO as a Gymnasium environment over the emulated league server.

### Description
One simulated RoboCup 3D league NAO (any of the five heterogeneous types) in a pybullet
world, driven at the league's 50 Hz agent cycle. The base environment has no task: it
rewards nothing and ends only when the simulation fails. Tasks (get-up, kick) plug in
through ``task`` (extra observations, reward, termination) and recorders through
``hooks``.

The league's 2026 robots (``robot="T1"``, ``"K1"``: ``NaoLab/T1-v0``, ``NaoLab/K1-v0``) live in
the same environment on the league's engine (``sim`` a ``LeagueWorldSettings``:
``nao_lab.sim.league_sim``): their joints in the MJCF's order, each target held by the server's
PD law with the settings' gains, their sensors as the server reports them (its frame), their
starts the monitor's placements (``standing_zero``, ``standing_bent_knees``: the ready stance,
``fall_back``/``lying_face_up``, ``fall_forward``/``lying_face_down``). Recorders see them on
the lean world with every body's pose (``LeagueWorldSettings.recording()``).

### Action Space
``action_mode="targets"`` (default): ``Box`` of the 20 controlled joints' target angles in
**degrees**, FC Portugal order without head1/head2 (type 4: 22, with the toes), bounded by
the league ranges (the dissertation's Table 4.1). Targets outside a range are clipped (the
server's joint stops would stop the joint there anyway); NaN or inf is refused with a
ValueError naming the joint. Each target becomes a capped speed command as league agents
compute it (``TargetTracker``); head and neck are held at 0.
``"targets_all"``: the same for every joint including head1/head2.
``"speeds"``: raw effector speeds, rad/s, every joint, bounded by each joint's speed limit.

| index | joint (targets mode) | unit |
|---|---|---|
| 0, 1 | lleg1, rleg1 (hip yaw-pitch) | deg |
| 2, 3 | lleg2, rleg2 (hip roll) | deg |
| 4, 5 | lleg3, rleg3 (hip pitch) | deg |
| 6, 7 | lleg4, rleg4 (knee) | deg |
| 8, 9 | lleg5, rleg5 (ankle pitch) | deg |
| 10, 11 | lleg6, rleg6 (ankle roll) | deg |
| 12, 13 | larm1, rarm1 (shoulder pitch) | deg |
| 14, 15 | larm2, rarm2 (shoulder roll) | deg |
| 16, 17 | larm3, rarm3 (elbow yaw) | deg |
| 18, 19 | larm4, rarm4 (elbow roll) | deg |

### Observation Space
``Box`` (float32), clipped to its bounds:

| index | observation | unit |
|---|---|---|
| 0 .. J-1 | joint angles of all J joints (22; type 4: 24), FC Portugal order | deg |
| J .. J+2 | gyroscope, torso frame (x right, y forward, z up) | deg/s |
| J+3 .. J+5 | accelerometer, torso frame (about +9.81 on z at rest) | m/s^2 |
| J+6 .. | the task's extra terms (``task.observation_terms``), in order | per term |
| last A | with ``observe_action``: the targets commanded last cycle (the previous action, clipped) | deg |

### Rewards
None in the base environment (0.0); a task's ``reward`` adds them, and ``info`` carries
its ``reward_<term>`` values.

### Starting State
``start_pose``: ``standing_zero``, ``standing_bent_knees``, ``lying_face_up``,
``lying_face_down``, ``fall_back``, ``fall_forward`` (a real fall from standing); a task with
``start_pose(rng)`` chooses one per episode (a get-up from either side). Each is built once
per world, restored from a snapshot on every reset; beam noise (``server``) from the
episode's seed.

### Episode End
``terminated`` when the simulation fails (NaN state or a body faster than
``server.blowup_speed``; ``info["sim_failed"] = True``) or the task says so; ``truncated``
after ``max_cycles`` steps (the registered ids: ``NaoLab/Nao-v0`` 500 cycles = 10 s;
``NaoLab/Kick-v0`` and ``NaoLab/TargetedKick-v0`` 750, the kick's 15 s; ``import nao_lab``
registers them). The environment truncates itself, rather than through Gymnasium's
``TimeLimit`` wrapper, so that its recorders see the episode end on the step that ends it.

### Arguments
| argument | default | meaning |
|---|---|---|
| robot | 0 | heterogeneous type 0..4, or a ``RobotModel`` |
| sim | ``PybulletSettings()`` (the faithful preset) | physics: a settings object of any engine (``gymnasium.make`` also takes a preset's name: ``"pybullet_fast"``, ``conf/sim/``) |
| referee | ``RefereeSettings()`` (``conf/referee/penetration.yaml``) | self-collision rule (mode, tolerance, penalty) |
| server | ``ServerSettings()`` (``conf/server/league.yaml``) | command delay, beam and sensor noise, blow-up speed |
| start_pose | "standing_zero" | see Starting State |
| action_mode | "targets" | see Action Space |
| ball | False | put a ball in the world (kick tasks) |
| task | None | an ``EnvTask`` |
| max_cycles | None | steps after which an episode is truncated (None: never) |
| observe_action | False | the previous action joins the observation (``targets`` modes) |

### Recorders
``hooks.subscribe(recorder)``: ``on_reset``, one ``after_step`` per cycle, ``on_episode_end``
(contract: nao_lab/recorders/hooks.py), each with a ``CycleRecord`` the recorder owns. A task
driving the environment adds what only it knows with ``annotate`` (the slot being played, a
target) and ends its own episodes with ``end_episode(terms)``.

### Info
``sim_time`` (s), ``head_height`` (m), ``fouls`` (this episode), ``new_fouls`` (this
step: time, pair, depth), ``frozen_joints`` (names), ``sim_failed``.

### Version History
v0: first version.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Protocol, Sequence

import gymnasium as gym
import numpy as np

from nao_lab.recorders.hooks import EpisodeHooks
from nao_lab.recorders.records import CycleRecord, RecordMaker, outcome_terms, record_maker
from nao_lab.robot import LeagueRobotSpec, robot_of
from nao_lab.robot.model import RobotModel
from nao_lab.sim.engines import make_simulator
from nao_lab.sim.league_settings import LeagueWorldSettings
from nao_lab.sim.poses import check_start
from nao_lab.sim.pybullet_backend import PybulletSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import Perception, ServerSettings

ACTION_MODES = ("targets", "targets_all", "speeds")


class ObservationTerm(Protocol):
    name: str
    low: np.ndarray
    high: np.ndarray

    def __call__(self, perception: Perception) -> np.ndarray: ...


class Term:
    """An observation term as tasks build them: a name, bounds and a function of the perception."""

    def __init__(self, name: str, low, high, fn) -> None:
        self.name, self.low, self.high, self._fn = name, np.asarray(low, float), np.asarray(high, float), fn

    def __call__(self, perception: Perception) -> np.ndarray:
        return self._fn(perception)


class EnvTask(Protocol):
    """What a task adds to the base environment."""

    observation_terms: Sequence[ObservationTerm]

    def on_reset(self, env: "NaoEnv", perception: Perception) -> None: ...

    def reward(self, perception: Perception, truncating: bool) -> tuple[float, dict[str, float]]:
        """This step's reward and its terms; ``truncating``: the environment ends the episode on
        this step (its time limit), so an episode's sparse reward is paid on it too."""

    def terminated(self, perception: Perception) -> bool: ...

    # the finished episode's outcome record (None until one finishes): what its end record carries
    outcome: Any


class NaoEnv(gym.Env):
    metadata = {"render_modes": []}

    def __init__(self, robot: int | str | RobotModel | LeagueRobotSpec = 0, sim: Any = None, referee: RefereeSettings | None = None,
                 server: ServerSettings | None = None, start_pose: str = "standing_zero",
                 action_mode: str = "targets", ball: bool = False, task: EnvTask | None = None,
                 max_cycles: int | None = None, observe_action: bool = False) -> None:
        for key, value in (("sim", sim), ("referee", referee), ("server", server)):
            if isinstance(value, str):
                raise TypeError(f"{key}={value!r}: NaoEnv takes settings objects (nao_lab.config.preset({key!r}, "
                                f"{value!r}); gymnasium.make takes a preset's name)")
        self.robot = robot_of(robot) if isinstance(robot, (int, str)) else robot
        # None: the classes' defaults, the faithful engine's (read from conf's default presets), or
        # for a league 2026 robot its league's world
        if sim is None:
            sim = PybulletSettings() if isinstance(self.robot, RobotModel) else LeagueWorldSettings()
        referee = RefereeSettings() if referee is None else referee
        server = ServerSettings() if server is None else server
        if action_mode not in ACTION_MODES:
            raise ValueError(f"env.action_mode={action_mode!r}: choose one of {', '.join(ACTION_MODES)}")
        check_start(self.robot, start_pose)
        self.start_pose, self.action_mode, self.task = start_pose, action_mode, task
        if max_cycles is not None and max_cycles < 1:
            raise ValueError(f"max_cycles={max_cycles} must be >= 1 (None: no limit)")
        self.max_cycles = max_cycles
        self.sim = make_simulator(self.robot, sim, referee, server, ball=ball)
        self.hooks = EpisodeHooks()
        self._open = False  # an episode has begun (on_reset) and not yet ended (on_episode_end)
        self._cycle = 0  # steps since the reset
        self._notes: dict[str, Any] = {}  # what the driving task annotated (slot, target)
        self._stepping = False  # within step (the task judging it)
        self._rolled: list[tuple[np.ndarray, np.ndarray]] = []  # the ball rolled out during this step, to record after it
        self._maker: RecordMaker | None = None  # built on the first record: none without recorders
        self._last_record: CycleRecord | None = None
        joints = self.robot.joints
        names = self.robot.controlled_joints if action_mode == "targets" else self.robot.joint_names
        self.action_joints = names
        self._action_idx = np.array([self.robot.joint_names.index(n) for n in names])
        if action_mode == "speeds":
            limit = np.array([j.max_speed for j in joints], np.float32)
            self.action_space = gym.spaces.Box(-limit, limit, dtype=np.float32)
        else:
            lo = np.degrees([self.robot.joint[n].lower for n in names]).astype(np.float32)
            hi = np.degrees([self.robot.joint[n].upper for n in names]).astype(np.float32)
            self.action_space = gym.spaces.Box(lo, hi, dtype=np.float32)
        self._action_low = self.action_space.low.astype(float)
        self._action_high = self.action_space.high.astype(float)
        # Measured angles can pass a stop by a little; the bounds leave room, then clip.
        lo = [np.degrees(j.lower) - 10 for j in joints] + [-1e4] * 3 + [-1e3] * 3
        hi = [np.degrees(j.upper) + 10 for j in joints] + [1e4] * 3 + [1e3] * 3
        self._terms = list(task.observation_terms) if task is not None else []
        for term in self._terms:
            lo += list(np.atleast_1d(term.low))
            hi += list(np.atleast_1d(term.high))
        if observe_action:
            if action_mode == "speeds":
                raise ValueError("observe_action is for the targets action modes")
            lo += list(self.action_space.low)
            hi += list(self.action_space.high)
        self.observe_action = observe_action
        self.observation_space = gym.spaces.Box(np.array(lo, np.float32), np.array(hi, np.float32), dtype=np.float32)
        self._obs_low, self._obs_high = self.observation_space.low, self.observation_space.high
        self._targets = np.zeros(len(joints))
        self._fouls = 0

    @property
    def fouls(self) -> int:
        """Self-collision fouls so far in this episode."""
        return self._fouls

    @property
    def commanded(self) -> np.ndarray:
        """The targets commanded last (the previous action, clipped; deg, ``action_joints`` order)."""
        return np.degrees(self._targets[self._action_idx])

    @property
    def recording(self) -> bool:
        """Is any recorder subscribed? (Records are built only then.)"""
        return bool(self.hooks.recorders)

    def annotate(self, **notes: Any) -> None:
        """What the task driving the episode knows and the records carry from now on: ``slot``
        (the behaviour's slot being played, -1 for none), ``target_xy`` (a target, world m)."""
        self._notes.update(notes)

    def _record(self, p: Perception, terms: dict[str, float] | None = None) -> CycleRecord:
        if self._maker is None:
            self._maker = record_maker(self.robot)
        notes = self._notes if not terms else dict(self._notes, reward_terms=terms)
        targets = None if self.action_mode == "speeds" else self._targets
        self._last_record = self._maker.make(self._cycle, p, targets, notes)
        return self._last_record

    # -- gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self.end_episode()  # an episode left unfinished (truncated outside, abandoned) ends here, once
        super().reset(seed=seed)
        pose = self.task.start_pose(self.np_random) if hasattr(self.task, "start_pose") else self.start_pose
        p = self.sim.reset(pose, self.np_random)
        # start by holding the pose the episode starts in (held joints included)
        self._targets = np.radians(p.q) if self.action_mode != "speeds" else np.zeros(len(p.q))
        self._fouls = 0
        self._cycle, self._notes, self._last_record = 0, {}, None
        self.reset_options = dict(options or {})  # for the task (a targeted kick's target, say)
        if self.task is not None:
            self.task.on_reset(self, p)
            p = self.sim.last  # the task may have changed the world (placed the ball)
        if self.hooks.recorders:
            self.hooks.on_reset(self._record(p))
        self._open = True
        return self._observe(p), self._info(p, {})

    def step(self, action):
        p, reward, terms, terminated, truncated = self._advance(action)
        return self._observe(p), float(reward), bool(terminated), bool(truncated), self._info(p, terms)

    def drive(self, action) -> tuple[bool, bool]:
        """``step`` for a task's own driver (a slot behaviour's player), which reads neither the
        observation nor the info: the same cycle, reward and records, without their cost.
        Returns (terminated, truncated)."""
        _, _, _, terminated, truncated = self._advance(action)
        return bool(terminated), bool(truncated)

    def _clipped(self, action: np.ndarray) -> np.ndarray:
        """An action within the action space's bounds (what ``drive`` and ``lookahead`` send)."""
        return np.minimum(np.maximum(action, self._action_low), self._action_high)

    def lookahead(self, actions: list) -> None:
        """The coming cycles' actions, known before they are taken (a slot behaviour's slots): a
        simulator that can step them in one exchange (the lean league world) is given them now,
        as ``drive`` will send them; each ``drive`` still takes one cycle, with the same actions."""
        ahead = getattr(self.sim, "lookahead", None)
        if ahead is None or self.action_mode == "speeds":
            return
        planned = []
        for action in actions:
            targets = self._targets.copy()
            targets[self._action_idx] = np.radians(self._clipped(np.asarray(action, dtype=float)))
            planned.append(targets)
        ahead(planned)

    def _advance(self, action):
        action = np.asarray(action, dtype=float)
        if action.shape != self.action_space.shape:
            raise ValueError(f"action has shape {action.shape}, expected {self.action_space.shape}")
        if not np.isfinite(action).all():
            bad = np.nonzero(~np.isfinite(action))[0][0]
            raise ValueError(f"action for joint {self.action_joints[bad]} is {action[bad]}: actions must be finite")
        action = self._clipped(action)
        if self.action_mode == "speeds":
            p = self.sim.step(action, self.np_random)
        else:
            self._targets[self._action_idx] = np.radians(action)
            p = self.sim.step_targets(self._targets, self.np_random)
        self._fouls += len(p.fouls)
        self._cycle += 1
        last = self.max_cycles is not None and self._cycle >= self.max_cycles
        self._stepping = True
        try:
            reward, terms = (0.0, {}) if self.task is None else self.task.reward(p, last)
        finally:
            self._stepping = False
        terminated = p.sim_failed or (self.task is not None and self.task.terminated(p))
        truncated = not terminated and last
        if self.hooks.recorders:
            self.hooks.after_step(self._record(p, terms))
            if self._rolled:
                self._send_rolled()
        if terminated or truncated:
            self.end_episode()
        return p, reward, terms, terminated, truncated

    def roll_ball(self, stop_speed: float, max_cycles: int) -> tuple[np.ndarray, int]:
        """The ball rolled on alone (``Simulator.roll_ball``); recorders see each rolled cycle as a
        ``rollout`` record, the robot held as it was last seen, after the step that rolled it (a
        task rolls it out from within ``step``, while judging that step)."""
        if not self.hooks.recorders:
            return self.sim.roll_ball(stop_speed, max_cycles)
        rolled: list[tuple[np.ndarray, np.ndarray]] = []
        out = self.sim.roll_ball(stop_speed, max_cycles, each=lambda pos, vel: rolled.append((pos.copy(), vel.copy())))
        self._rolled.extend(rolled)
        if not self._stepping:
            self._send_rolled()
        return out

    def _send_rolled(self) -> None:
        if self._last_record is None:
            self._rolled.clear()
            return
        cycle, k = self.sim.cycle, self._cycle  # the robot's world has not moved on: its cycle stays
        for pos, vel in self._rolled:
            k += 1
            self._last_record = RecordMaker.rolled(self._last_record, k, k * cycle, pos, vel)
            self.hooks.after_step(self._last_record)
        self._rolled.clear()

    def end_episode(self, terms: dict[str, float] | None = None) -> None:
        """The episode is over (terminated, truncated, or a task's own loop stopped it, giving
        its outcome as ``terms``; else the task's finished ``outcome``, if any): ``on_episode_end``
        fires once, here; later calls, and the next reset, do nothing more."""
        if self._open:
            self._open = False
            if self.hooks.recorders:
                if terms is None and getattr(self.task, "outcome", None) is not None:
                    terms = outcome_terms(self.task.outcome)
                record = self._last_record if self._last_record is not None else self._record(self.sim.last)
                if terms:
                    record = replace(record, reward_terms=dict(terms))
                self.hooks.on_episode_end(record)

    def close(self) -> None:
        self.end_episode()
        self.sim.close()

    # -- helpers ---------------------------------------------------------------------------
    def _observe(self, p: Perception) -> np.ndarray:
        parts = [p.q, p.gyro, p.acc] + [np.atleast_1d(term(p)) for term in self._terms]
        if self.observe_action:
            parts.append(self.commanded)
        obs = np.concatenate(parts).astype(np.float32)
        if not np.isfinite(obs).all():  # a failed simulation still returns a valid observation
            np.nan_to_num(obs, copy=False, nan=0.0)
        return np.minimum(np.maximum(obs, self._obs_low), self._obs_high)

    def _info(self, p: Perception, terms: dict[str, float]) -> dict[str, Any]:
        info = {
            "sim_time": p.time, "head_height": float(p.head_pos[2]), "fouls": self._fouls,
            "new_fouls": [{"time": f.time, "pair": f.pair, "depth": f.depth} for f in p.fouls],
            "frozen_joints": [n for n, fr in zip(self.robot.joint_names, p.frozen) if fr] if p.frozen.any() else [],
            "sim_failed": p.sim_failed,
        }
        info.update({f"reward_{k}": v for k, v in terms.items()})
        return info

