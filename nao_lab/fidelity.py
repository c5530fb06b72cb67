"""``make fidelity``: replay the league server's own traces and measure how far we are.

The traces (``../shared/reference/simspark_traces``, recorded on rcssserver3d 0.7.3 for the
five types) hold, per 20 ms cycle, the speed commands an agent sent and what the server
reported. Every experiment here starts our robot in the server's recorded state (joint
angles, torso tilt from the accelerometer, heading, head position) and replays the recorded
commands open loop through our league emulation (one-cycle delay, speed clamp):

- stand: the Zero-pose hold; joint RMS error and the head height against the server's;
- sweep: each joint's segment (+30, -30, back to ZBK, 0.8 s each) re-started from the
  server's state at its beginning; RMS error of the swept joint and of all joints, outside
  the segments in which the robot tipped over on the server;
- get-ups (back, front): from the start of the fall (standing in Zero) and from the start of
  the get-up (lying); the head-height curve's RMS error and the outcome (standing or not);
- kick: from the bent-knee stance just before the kick, the ball where the trainer put it; ball
  distance and direction, the ball's top speed;
- kick_long (type 0; ``r0_kick_long``): the same for the server's own long kick (a 3-slot kick
  CMA-ES found on the server: 5.28 m, standing);
- kick_ours (type 0): the same for our own committed kick as the server played it
  (``experiments/kick/server/r0_best_kick``, recorded with ``../shared/simspark/record.py long``);
- ball (type 0; ``r0_ball_contact``): the server's calibration shots repeated here, the robot
  standing in the bent-knee stance: roll-outs set sliding without spin (distance, speed after
  the first cycle), a drop from 0.5 m (bounce apexes), launches at an elevation (distance,
  first landing, apex), and shots at the right foot's front face (rebound over incoming speed).

Closed loop (``getup_closed``): FC Portugal's get-ups played as on the server, from our own fall,
through ``mode=evaluate experiment=fcp_getup`` (its Get_Up state 0, slot engine and Zero_Bent_Knees,
the server's self-collision test): stands or not without noise, and the success rate over
``--trials`` trials with the evaluation's noise.

Closed loop (``kick_closed``): the server's kicks played here as on the server, through ``mode=evaluate``
without the referee's freeze (the traces were made without the rule): FC Portugal's Kick_Motion
from the trace's start (``experiment=fcp_kick_r<N>``), ``r0_kick_long.xml`` after its server
episode's 0.2 s in the stance, and our ``best_kick.xml`` as the file records (on the engine
it was made on); distance, direction and fall without noise, and over ``--trials`` noisy trials.

``make fidelity`` measures every engine (``--sim pybullet mujoco``), writes ``bench/fidelity.json``
and prints each engine's table, then the figures side by side. Setting overrides
(``--set friction=2``) measure other settings of one engine.
"""

from __future__ import annotations

import argparse
import csv
import json
import logging
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_dir
from tabulate import tabulate

from nao_lab.behaviours import xml_io
from nao_lab.config import preset, register, typed
from nao_lab.paths import CONF_DIR, ROOT
from nao_lab.records import write_json
from nao_lab.robot import build_robot
from nao_lab.robot import facts as F
from nao_lab.robot.kinematics import axis_angle, body_poses, lowest_point
from nao_lab.robot.model import RobotModel
from nao_lab.sim.backend import StartState
from nao_lab.sim.engines import make_backend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator
from nao_lab.skills import judge

log = logging.getLogger("nao_lab.fidelity")
TRACES = ROOT.parent / "shared" / "reference" / "simspark_traces"
STANDING_HEAD = 0.45  # m: a get-up stood when the head ends above this (ZBK head: 0.507 m)


@dataclass
class Trace:
    """One recorded server run: per-row arrays (model joint order for q and cmd) and its sidecar."""

    robot: RobotModel
    q: np.ndarray  # deg, raw server sign
    cmd: np.ndarray  # rad/s
    acc: np.ndarray
    head: np.ndarray  # (rows, 3) head centre, m
    yaw: np.ndarray  # deg, heading of the head
    ball: np.ndarray  # (rows, 3), NaN where absent
    meta: dict

    def phase(self, name: str) -> tuple[int, int]:
        for p in self.meta["phases"]:
            if p["phase"] == name:
                return p["first_row"], p["last_row"]
        raise KeyError(name)


def load_trace(type_id: int, experiment: str, folder: Path = TRACES) -> Trace:
    robot = build_robot(type_id)
    path = folder / f"r{type_id}_{experiment}.csv"
    with path.open() as fh:
        rows = list(csv.DictReader(fh))

    def col(name, default=np.nan):
        return np.array([float(r[name]) if r.get(name, "") != "" else default for r in rows])

    q = np.stack([col(f"q_{j.name}_deg") for j in robot.joints], 1)
    cmd = np.stack([col(f"cmd_{j.effector}_radps", 0.0) for j in robot.joints], 1)
    acc = np.stack([col(f"acc_{a}_mps2") for a in "xyz"], 1)
    head = np.stack([col(f"head_{a}_m") for a in "xyz"], 1)
    ball = np.stack([col(f"ball_{a}_m") for a in "xyz"], 1)
    meta = json.loads(path.with_suffix(".json").read_text())
    return Trace(robot, q, cmd, acc, head, col("head_yaw_deg"), ball, meta)


def state_at(trace: Trace, row: int) -> StartState:
    """The server's state at ``row`` as a start state: joints as recorded, torso tilt from the
    accelerometer (the robot is taken to be at rest), heading from the head, height from the head."""
    robot = trace.robot
    q = np.radians(trace.q[row])
    a = trace.acc[row]
    up = np.array([a[1], -a[0], a[2]])  # rsg -> URDF torso frame: where "up" points, seen from the torso
    up /= np.linalg.norm(up)
    # tilt: the rotation taking the torso's z onto world up (R^T e_z = up)
    axis = np.cross(up, [0.0, 0.0, 1.0])
    s, c = np.linalg.norm(axis), up[2]
    tilt = np.eye(3) if s < 1e-9 else axis_angle(axis / s, math.atan2(s, c))
    poses = body_poses(robot, q)
    head_rel = poses["head"][0]
    # heading: turn about world z until the head's forward axis points along the recorded yaw
    fwd = tilt @ poses["head"][1][:, 0]
    turn = math.radians(trace.yaw[row]) - math.atan2(fwd[1], fwd[0])
    rot = axis_angle(np.array([0.0, 0.0, 1.0]), turn) @ tilt
    pos = trace.head[row] - rot @ head_rel
    pos[2] = max(pos[2], -lowest_point(robot, q, rot) - 0.001)  # never start inside the ground
    return StartState(tuple(pos), _quat(rot), tuple(q))


def _quat(R: np.ndarray) -> tuple[float, float, float, float]:
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    n = math.sqrt(w * w + x * x + y * y + z * z)
    return (x / n, y / n, z / n, w / n)


def replay(sim: Simulator, trace: Trace, first: int, last: int, ball: bool = False) -> dict[str, np.ndarray]:
    """Start at row ``first`` and send the recorded commands of rows first..last-1.

    Our row k+1 answers the command of row k, as on the server; the commands of the two rows
    before ``first`` are the ones in flight at the start.
    """
    sim.start_from(state_at(trace, first), realised=trace.cmd[max(first - 2, 0)], in_flight=trace.cmd[max(first - 1, 0)])
    if ball:
        sim.backend.place_ball(tuple(trace.ball[first]))
    q, head, balls = [sim.last.q.copy()], [sim.last.head_pos.copy()], [sim.backend.state().ball_pos]
    for row in range(first, last):
        p = sim.step(trace.cmd[row])
        q.append(p.q.copy())
        head.append(p.head_pos.copy())
        balls.append(None if p.ball_pos is None else p.ball_pos.copy())
        if p.sim_failed:
            break
    out = {"q": np.array(q), "head": np.array(head)}
    if ball:
        out["ball"] = np.array(balls)
    return out


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.nanmean(np.square(a)))) if a.size else float("nan")


def fidelity_stand(sim: Simulator, trace: Trace) -> dict:
    first, last = trace.phase("zero_hold")
    ours = replay(sim, trace, first, last)
    n = len(ours["q"])
    err = ours["q"] - trace.q[first:first + n]
    return {"joint_rms_deg": _rms(err), "head_height_server": float(trace.head[last, 2]),
            "head_height_ours": float(ours["head"][-1, 2]),
            "head_height_error_m": float(ours["head"][-1, 2] - trace.head[last, 2])}


def fidelity_sweep(sim: Simulator, trace: Trace) -> dict:
    robot = trace.robot
    per_joint, all_err, tipped = {}, [], []
    for idx, j in enumerate(robot.joints):
        phases = [p for p in trace.meta["phases"] if p["phase"].startswith(f"sweep_j{j.index:02d}_")]
        if not phases:
            continue
        first, last = phases[0]["first_row"], phases[-1]["last_row"]
        if np.nanmin(trace.head[first:last + 1, 2]) < 0.40:  # the robot tipped over on the server
            tipped.append(j.name)
            continue
        ours = replay(sim, trace, first, last)
        n = len(ours["q"])
        err = ours["q"] - trace.q[first:first + n]
        per_joint[j.name] = _rms(err[:, idx])
        all_err.append(err)
    stacked = np.concatenate(all_err) if all_err else np.zeros((0, len(robot.joints)))
    return {"swept_joint_rms_deg": per_joint, "swept_joint_rms_mean_deg": float(np.mean(list(per_joint.values()))),
            "all_joints_rms_deg": _rms(stacked), "skipped_tipped": tipped}


def fidelity_getup(sim: Simulator, trace: Trace) -> dict:
    out = {"server_stands": bool(trace.meta.get("result", {}).get("success",
                                 trace.head[-1, 2] > STANDING_HEAD))}
    out["server_stands"] = bool(trace.head[-1, 2] > STANDING_HEAD)
    end = len(trace.q) - 1
    for start in ("fall", "getup_zero"):
        first, _ = trace.phase(start)
        ours = replay(sim, trace, first, end)
        n = len(ours["head"])
        err = ours["head"][:, 2] - trace.head[first:first + n, 2]
        out[f"from_{start}"] = {"stands": bool(ours["head"][-1, 2] > STANDING_HEAD),
                                "head_final_m": float(ours["head"][-1, 2]), "head_rms_m": _rms(err)}
    return out


def ball_decay_time(ball: np.ndarray, cycle: float = F.CYCLE) -> float:
    """Time constant (s) of a rolling ball's speed, v ~ exp(-t / tau): a log-linear fit over
    the cycles after its fastest, while it is slower than 80% of that and faster than 0.2 m/s
    (the contact's start and the last creep left out). NaN if it never rolled."""
    v = np.linalg.norm(np.diff(ball[:, :2], axis=0), axis=1) / cycle
    if len(v) < 10:  # a replay that failed early
        return float("nan")
    k = int(np.argmax(v))
    t = np.nonzero((v[k:] < 0.8 * v[k]) & (v[k:] > 0.2))[0]
    if v[k] < 0.5 or len(t) < 10:
        return float("nan")
    slope = np.polyfit(t * cycle, np.log(v[k:][t]), 1)[0]
    return float(-1.0 / slope)


def fidelity_kick(sim: Simulator, trace: Trace) -> dict:
    # the trainer's ball appears a few rows into "ball_placed": start just before the kick
    first = trace.phase("kick_slot")[0] - 5
    end = len(trace.q) - 1
    ours = replay(sim, trace, first, end, ball=True)
    start_ball = trace.ball[first]

    def dist_dir(final):
        d = final[:2] - start_ball[:2]
        return float(np.linalg.norm(d)), float(math.degrees(math.atan2(d[1], d[0])))

    server = dist_dir(trace.ball[end])
    mine = dist_dir(ours["ball"][-1])
    n = len(ours["ball"])
    return {"server_ball_speed_max_mps": _top_speed(trace.ball[first:first + n]), "ours_ball_speed_max_mps": _top_speed(ours["ball"]),
            "server_ball_decay_s": ball_decay_time(trace.ball[first + 5:]),
            "ours_ball_decay_s": ball_decay_time(ours["ball"][5:]),
            "server_distance_m": server[0], "server_direction_deg": server[1],
            "ours_distance_m": mine[0], "ours_direction_deg": mine[1],
            "distance_ratio": mine[0] / server[0] if server[0] > 0 else float("nan"),
            "server_fell": bool(trace.head[end, 2] < 0.3), "ours_fell": bool(ours["head"][-1, 2] < 0.3)}


def _top_speed(ball: np.ndarray, cycle: float = F.CYCLE) -> float:
    """The ball's largest speed over one cycle (m/s)."""
    v = np.linalg.norm(np.diff(ball, axis=0), axis=1) / cycle
    return float(np.nanmax(v)) if len(v) else float("nan")


BALL_SPOT = np.array([3.0, 6.0])  # where the server's shots were made, from the robot: (-10, 6) - (-13, 0)


def _ball_run(sim: Simulator, pos, vel, cycles: int, stop_speed: float = 0.0) -> np.ndarray:
    """The ball's positions, cycle by cycle, from ``pos`` at ``vel`` (no spin), the robot holding still."""
    sim.place_ball(tuple(pos), tuple(vel))
    out = [np.asarray(pos, float)]
    for _ in range(cycles):
        p = sim.step(None)
        out.append(p.ball_pos.copy())
        if stop_speed and np.linalg.norm(out[-1][:2] - out[-2][:2]) / sim.cycle < stop_speed:
            break
    return np.array(out)


def _rest_height(sim: Simulator) -> float:
    return float(_ball_run(sim, (*BALL_SPOT, 0.045), (0.0, 0.0, 0.0), 25)[-1, 2])


def _apexes(z: np.ndarray, n: int) -> list[float]:
    """The first ``n`` local maxima of a bouncing ball's height after its first impact."""
    k = int(np.argmin(z[:60]))
    peaks = [float(z[i]) for i in range(k + 1, len(z) - 1) if z[i] >= z[i - 1] and z[i] > z[i + 1]]
    return peaks[:n]


def fidelity_ball(sim: Simulator, folder: Path = TRACES) -> dict:
    """The server's ball calibration (r0_ball_contact.json) repeated: each figure ours / server."""
    ref = json.loads((folder / "r0_ball_contact.json").read_text())
    sim.reset("standing_bent_knees")
    rest = _rest_height(sim)
    out: dict = {"rest_height_m": [rest, ref["drop"]["rest_centre_m"]]}
    rollout = []
    for r in ref["rollout"]:
        v = r["v0_mps"]
        traj = _ball_run(sim, (*BALL_SPOT, rest), (v, 0.0, 0.0), 600, stop_speed=0.005)
        speed1 = float(np.linalg.norm(traj[2, :2] - traj[1, :2]) / sim.cycle)
        rollout.append({"v0_mps": v, "distance_m": [float(np.linalg.norm(traj[-1, :2] - traj[0, :2])), r["distance_m"]],
                        "speed_after_first_cycle_mps": [speed1, r["speed_first_cycles_mps"][1]]})
    out["rollout"] = rollout
    drop = ref["drop"]
    z = _ball_run(sim, (*BALL_SPOT, drop["release_centre_m"]), (0.0, 0.0, 0.0), 200)[:, 2]
    out["drop_apex_m"] = [_apexes(z, len(drop["apex_centre_m"])), drop["apex_centre_m"]]
    launch = []
    for r in ref["launch"]:
        th = math.radians(r["elevation_deg"])
        v = (r["v0_mps"] * math.cos(th), 0.0, r["v0_mps"] * math.sin(th))
        traj = _ball_run(sim, (*BALL_SPOT, rest), v, 600, stop_speed=0.005)
        d = np.linalg.norm(traj[:, :2] - traj[0, :2], axis=1)
        low = np.nonzero(traj[1:, 2] <= rest + 0.002)[0]  # first landing: back at rest height
        launch.append({"v0_mps": r["v0_mps"], "elevation_deg": r["elevation_deg"],
                       "distance_m": [float(d[-1]), r["distance_m"]],
                       "first_landing_m": [float(d[low[0] + 1]) if low.size else float("nan"), r["first_landing_m"]],
                       "apex_m": [float(traj[:, 2].max()), r["apex_m"]]})
    out["launch"] = launch
    out["foot"] = foot_shots(sim, ref, rest)
    return out


def foot_shots(sim: Simulator, ref: dict, rest: float) -> list[dict]:
    """The server's shots at the standing right foot's front face (r0_ball_contact.json's "foot"):
    the ball set rolling at it from 2 cm (contact.py's gap), its fastest approach and its fastest
    rebound within 8 cycles (the server's measure), each as [ours, server]."""
    foot_box = sim.box_names.index("rfoot")
    half = sim.robot.body["rfoot"].size[0] / 2
    foot = []
    for r in ref["foot"]:
        sim.reset("standing_bent_knees")
        centre, rot = sim.last.box_pos[foot_box].copy(), sim.last.box_rot[foot_box].copy()
        ahead = rot[:, 0] / np.linalg.norm(rot[:2, 0])  # the foot's forward axis, flat
        ahead[2] = 0.0
        start = centre[:2] + ahead[:2] * (half + F.BALL_RADIUS + 0.02)  # contact.py's 2 cm gap
        v = r["v_shot_mps"]
        traj = _ball_run(sim, (*start, rest), (-v * ahead[0], -v * ahead[1], 0.0), 8)
        along = np.diff(traj[:, :2], axis=0) @ ahead[:2] / sim.cycle  # + = away from the foot
        incoming = float(-along.min())
        rebound = float(along[int(np.argmin(along)) + 1:].max(initial=0.0))
        foot.append({"v_shot_mps": v, "incoming_mps": [incoming, r["incoming_mps_before_contact"]],
                     "rebound_mps": [rebound, r["rebound_mps"]],
                     "rebound_over_incoming": [rebound / incoming if incoming > 0 else float("nan"),
                                               r["rebound_over_incoming"]]})
    return foot


def rebound_errors(shots: list[dict]) -> list[float]:
    """Each shot's rebound speed over the server's, minus 1."""
    return [s["rebound_mps"][0] / s["rebound_mps"][1] - 1 for s in shots]


EXPERIMENTS = {"stand": fidelity_stand, "sweep": fidelity_sweep, "getup_back": fidelity_getup,
               "getup_front": fidelity_getup, "kick": fidelity_kick, "kick_long": fidelity_kick,
               "kick_ours": fidelity_kick, "ball": fidelity_ball}
ONE_TYPE = {"ball": 0, "kick_long": 0, "kick_ours": 0}  # experiments recorded for one robot type only
# our own kick played on the server (../shared/simspark/record.py long; experiments/kick/server/README.md)
SERVER_RUNS = ROOT / "experiments" / "kick" / "server"
OUR_KICK = "best_kick"  # its trace: SERVER_RUNS / r0_<name>.csv, .json; the file: experiments/kick/<name>.xml
TRACE_OF = {"kick_ours": (SERVER_RUNS, OUR_KICK)}  # experiments whose trace is not <folder>/r<N>_<name>


def measure(settings, types=range(5), experiments=tuple(EXPERIMENTS), folder: Path = TRACES) -> dict:
    results: dict = {}
    for t in types:
        robot = build_robot(t)
        sim = Simulator(robot, make_backend(robot, settings, ball=True),
                        RefereeSettings(penalty="off"), ServerSettings())
        for name in experiments:
            if name in ONE_TYPE and ONE_TYPE[name] != t:
                continue
            if name == "ball":  # the calibration shots: no trace to replay
                results.setdefault(name, {})[f"r{t}"] = EXPERIMENTS[name](sim, folder)
                continue
            where, trace = TRACE_OF.get(name, (folder, name))
            results.setdefault(name, {})[f"r{t}"] = EXPERIMENTS[name](sim, load_trace(t, trace, where))
        sim.close()
    return results


QUIET = ["evaluate.beam_noise_xy=0", "evaluate.beam_noise_angle=0", "evaluate.noise_joint=0",
         "evaluate.noise_command=0"]  # a closed-loop play without noise, as the server's traces
FCP_GETUPS = ROOT.parent / "shared" / "fcp" / "behaviors" / "slot"


def closed_loop_getups(sim: str, overrides: list[str], types=range(5), trials: int = 20) -> dict:
    """FC Portugal's get-ups through mode=evaluate experiment=fcp_getup on ``sim`` (a preset name
    and its ``sim.<key>=<value>`` overrides): noiseless (one trial) and over ``trials`` noisy ones."""
    register()  # the schemas the composed config extends

    out: dict = {}
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        for t in types:
            for fall, name in (("back", "Get_Up_Back"), ("front", "Get_Up_Front")):
                base = ["mode=evaluate", "experiment=fcp_getup", f"robot=nao{t}", f"task.fall={fall}", f"sim={sim}",
                        *overrides, f"behaviour.file={FCP_GETUPS / f'r{t}' / f'{name}.xml'}", "evaluate.workers=0"]
                calm = judge(typed(compose(config_name="config", overrides=[*base, "evaluate.trials=1", *QUIET])))
                noisy = judge(typed(compose(config_name="config", overrides=[*base, f"evaluate.trials={trials}"])))
                trace = load_trace(t, f"getup_{fall}")
                out.setdefault(f"r{t}", {})[fall] = {
                    "server_stands": bool(trace.head[-1, 2] > STANDING_HEAD),
                    "noiseless_stands": bool(calm.figures["success_rate"] > 0),
                    "success_rate": noisy.figures["success_rate"], "trials": trials}
    return out


KICK_LONG = TRACES / "r0_kick_long.xml"


def _server_kick(meta: dict) -> tuple[float, float, bool]:
    r = meta["result"]
    return r["distance_m"], r["direction_deg"], bool(r["fell"])


def closed_loop_kicks(sim: str, overrides: list[str], types=range(5), trials: int = 20) -> dict:
    """The server's kicks played closed loop here through ``mode=evaluate``: FC Portugal's Kick_Motion
    from the trace's start (``experiment=fcp_kick_r<N>``) and the server-optimised long kick
    (``r0_kick_long.xml``, its episode's 0.2 s with the ball in place), without the referee's
    freeze (the traces were made without the rule), noiseless and over ``trials`` noisy trials."""
    register()  # the schemas the composed config extends

    def play(base: list[str], server: tuple[float, float, bool]) -> dict:
        calm = judge(typed(compose(config_name="config", overrides=[*base, "evaluate.trials=1", *QUIET]))).figures
        noisy = judge(typed(compose(config_name="config", overrides=[*base, f"evaluate.trials={trials}"]))).figures
        return {"server_distance_m": server[0], "server_direction_deg": server[1], "server_fell": server[2],
                "noiseless_distance_m": calm["travel_mean"], "noiseless_direction_deg": calm["direction_mean_deg"],
                "noiseless_fell": bool(calm["fall_rate"]), "noiseless_touch": calm["touched_by_counts"],
                "distance_ratio": calm["travel_mean"] / server[0],
                "noisy_distance_m": noisy["travel_mean"], "noisy_fall_rate": noisy["fall_rate"], "trials": trials}

    out: dict = {"fcp": {}}
    common = ["mode=evaluate", f"sim={sim}", *overrides, "referee.penalty=off", "evaluate.workers=0"]
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        for t in types:
            server = _server_kick(json.loads((TRACES / f"r{t}_kick.json").read_text()))
            out["fcp"][f"r{t}"] = play([*common, f"experiment=fcp_kick_r{t}"], server)
        if 0 in types:
            server = _server_kick(json.loads((TRACES / "r0_kick_long.json").read_text()))
            out["long"] = play([*common, "task=kick", "robot=nao0", f"behaviour.file={KICK_LONG}", "behaviour.profile=linear",
                                "task.settle_time=0.2"], server)
            ours = ROOT / "experiments" / "kick" / f"{OUR_KICK}.xml"
            if xml_io.recorded(ours).get("sim.engine") == preset("sim", sim).engine:  # played where it was made
                server = _server_kick(json.loads((SERVER_RUNS / f"r0_{OUR_KICK}.json").read_text()))
                # as the file records (its 0.5 s in the stance; the server gives 2.87 m after 0.2 or 0.5 s)
                out["ours"] = play([*common, "task=kick", f"behaviour.file={ours}"], server)
    return out


def table(results: dict) -> str:
    lines = []
    if "stand" in results:
        lines.append("stand (Zero held 3 s):   " + "  ".join(
            f"{k}: head {v['head_height_ours']:.3f}/{v['head_height_server']:.3f} m ({1000 * v['head_height_error_m']:+.1f} mm), joints {v['joint_rms_deg']:.2f} deg"
            for k, v in results["stand"].items()))
    if "sweep" in results:
        lines.append("sweep (RMS, swept joint mean / all joints; tipped segments skipped):")
        for k, v in results["sweep"].items():
            worst = max(v["swept_joint_rms_deg"].items(), key=lambda kv: kv[1])
            lines.append(f"  {k}: {v['swept_joint_rms_mean_deg']:.2f} / {v['all_joints_rms_deg']:.2f} deg, worst {worst[0]} {worst[1]:.2f}, skipped {','.join(v['skipped_tipped']) or '-'}")
    for g in ("getup_back", "getup_front"):
        if g in results:
            lines.append(f"{g} (server stands? / ours from the fall, from lying; head RMS):")
            for k, v in results[g].items():
                a, b = v["from_fall"], v["from_getup_zero"]
                lines.append(f"  {k}: server {'stands' if v['server_stands'] else 'falls'}; ours {'stands' if a['stands'] else 'falls'} "
                             f"({a['head_rms_m']:.3f} m), {'stands' if b['stands'] else 'falls'} ({b['head_rms_m']:.3f} m)")
    if "getup_closed" in results:
        lines.append("FC Portugal's get-ups closed loop from our fall (server / ours without noise / ours over noisy trials):")
        for k, v in results["getup_closed"].items():
            lines.append("  " + k + ": " + "; ".join(
                f"{fall} {'stands' if g['server_stands'] else 'falls'} / {'stands' if g['noiseless_stands'] else 'falls'} / "
                f"{100 * g['success_rate']:.0f}% of {g['trials']}" for fall, g in v.items()))
    if "ball" in results:
        for k, v in results["ball"].items():
            ro = v["rollout"]
            lines.append(f"ball ({k}; ours / server): rest {v['rest_height_m'][0]:.4f} / {v['rest_height_m'][1]:.4f} m; "
                         f"drop apexes {' '.join(f'{a:.3f}' for a in v['drop_apex_m'][0])} / "
                         f"{' '.join(f'{a:.3f}' for a in v['drop_apex_m'][1])} m")
            lines.append("  roll-out distance ratio " + " ".join(
                f"{r['v0_mps']:g}:{r['distance_m'][0] / r['distance_m'][1]:.2f}" for r in ro))
            lines.append("  launch distance ratio " + " ".join(
                f"{r['v0_mps']:g}@{r['elevation_deg']:g}:{r['distance_m'][0] / r['distance_m'][1]:.2f}" for r in v["launch"]))
            lines.append("  foot shots: rebound m/s (ours/server, error) " + "  ".join(
                f"{r['v_shot_mps']:g}: {r['rebound_mps'][0]:.3f}/{r['rebound_mps'][1]:.3f} ({100 * e:+.0f}%)"
                for r, e in zip(v["foot"], rebound_errors(v["foot"]))))
    for name, title in (("kick", "kick from ZBK"), ("kick_long", "the server's long kick (r0_kick_long)"),
                        ("kick_ours", f"our kick on the server ({OUR_KICK})")):
        if name not in results:
            continue
        lines.append(f"{title}, open loop (distance m, direction deg; ours / server):")
        for k, v in results[name].items():
            lines.append(f"  {k}: {v['ours_distance_m']:.2f} / {v['server_distance_m']:.2f} m (ratio {v['distance_ratio']:.2f}), "
                         f"{v['ours_direction_deg']:+.0f} / {v['server_direction_deg']:+.0f} deg, fell {v['ours_fell']}/{v['server_fell']}, "
                         f"rolling decay {v['ours_ball_decay_s']:.2f} / {v['server_ball_decay_s']:.2f} s, "
                         f"top ball speed {v['ours_ball_speed_max_mps']:.2f} / {v['server_ball_speed_max_mps']:.2f} m/s")
    if "kick_closed" in results:
        c = results["kick_closed"]
        lines.append("the server's kicks closed loop, no referee (ours noiseless / server: distance m, direction deg, fell; "
                     "ours over noisy trials):")
        rows = [(f"FC Portugal {k}", v) for k, v in c["fcp"].items()]
        rows += [(name, c[key]) for key, name in (("long", "r0_kick_long"), ("ours", OUR_KICK)) if key in c]
        for name, v in rows:
            lines.append(f"  {name}: {v['noiseless_distance_m']:.2f} / {v['server_distance_m']:.2f} m (ratio {v['distance_ratio']:.2f}), "
                         f"{v['noiseless_direction_deg']:+.0f} / {v['server_direction_deg']:+.0f} deg, fell {v['noiseless_fell']}/{v['server_fell']}, "
                         f"first touch {v['noiseless_touch']}; noisy {v['noisy_distance_m']:.2f} m, falls {100 * v['noisy_fall_rate']:.0f}% of {v['trials']}")
    return "\n".join(lines)


def _span(values) -> list[float]:
    values = list(values)
    return [min(values), max(values)]


def summary(engines: dict) -> dict:
    """The issue's fidelity figures per engine, for the side-by-side table and the README."""
    out = {}
    for name, e in engines.items():
        r = e["results"]
        f: dict = {}
        if "stand" in r:
            f["stand_height_error_mm"] = max(abs(1000 * v["head_height_error_m"]) for v in r["stand"].values())
        if "sweep" in r:
            f["sweep_swept_rms_deg"] = _span(v["swept_joint_rms_mean_deg"] for v in r["sweep"].values())
            f["sweep_all_rms_deg"] = _span(v["all_joints_rms_deg"] for v in r["sweep"].values())
        for g in ("getup_back", "getup_front"):
            if g in r:
                f[f"{g}_replays_matching"] = sum(
                    (v[s]["stands"] == v["server_stands"]) for v in r[g].values() for s in ("from_fall", "from_getup_zero"))
                f[f"{g}_replays"] = 2 * len(r[g])
        if "getup_closed" in r:
            c = [(g["server_stands"], g["noiseless_stands"], g["success_rate"]) for v in r["getup_closed"].values()
                 for g in v.values()]
            f["closed_loop_matching"] = sum(s == o for s, o, _ in c)
            f["closed_loop_getups"] = len(c)
            f["closed_loop_success_when_server_stands"] = _span(x for s, _, x in c if s)
        if "kick" in r:
            f["kick_distance_ratio"] = [v["distance_ratio"] for v in r["kick"].values()]
        for exp in ("kick_long", "kick_ours"):  # the server's long kick, ours: open loop
            if exp in r:
                v = r[exp]["r0"]
                f[f"{exp}_open_distance_ratio"] = v["distance_ratio"]
                f[f"{exp}_open_direction_error_deg"] = v["ours_direction_deg"] - v["server_direction_deg"]
        if "kick_closed" in r:
            c = r["kick_closed"]
            f["fcp_kick_closed_distance_ratio"] = [v["distance_ratio"] for v in c["fcp"].values()]
            for key, exp in (("long", "kick_long"), ("ours", "kick_ours")):
                if key in c:
                    f[f"{exp}_closed_distance_ratio"] = c[key]["distance_ratio"]
                    f[f"{exp}_closed_direction_error_deg"] = c[key]["noiseless_direction_deg"] - c[key]["server_direction_deg"]
        if "ball" in r:
            b = r["ball"]["r0"]
            f["ball_drop_apex_error_m"] = max(abs(a - s) for a, s in zip(*b["drop_apex_m"]))
            f["ball_rollout_ratio"] = _span(x["distance_m"][0] / x["distance_m"][1] for x in b["rollout"])
            f["ball_launch_ratio"] = _span(x["distance_m"][0] / x["distance_m"][1] for x in b["launch"])
            f["ball_foot_rebound_error"] = rebound_errors(b["foot"])  # per shot (1, 2, 4, 8 m/s): ours / server - 1
        out[name] = f
    return out


def side_by_side(summ: dict) -> str:
    names = list(summ)
    keys = [k for k in summ[names[0]] if all(k in summ[n] for n in names)]

    def fmt(v):
        if isinstance(v, list):
            return "-".join(f"{x:.2f}" for x in v) if len(v) == 2 else " ".join(f"{x:.2f}" for x in v)
        return f"{v:.3f}" if isinstance(v, float) else str(v)
    return tabulate([[k, *(fmt(summ[n][k]) for n in names)] for k in keys], ["", *names], disable_numparse=True)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", nargs="+", default=["pybullet", "mujoco"], help="sim presets (conf/sim/<name>.yaml)")
    parser.add_argument("--set", nargs="*", default=[], help="setting overrides of every --sim, e.g. friction=2")
    parser.add_argument("--types", nargs="*", type=int, default=list(range(5)))
    parser.add_argument("--experiments", nargs="*", default=[*EXPERIMENTS, "getup_closed", "kick_closed"])
    parser.add_argument("--trials", type=int, default=20, help="noisy trials of each closed-loop get-up")
    parser.add_argument("--out", default=str(ROOT / "bench" / "fidelity.json"))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    if not TRACES.exists():
        raise SystemExit(f"error: {TRACES} is absent; make fidelity needs the shared reference traces")
    engines = {}
    for name in args.sim:
        settings = preset("sim", name)
        changes = {}
        for item in args.set:
            key, _, value = item.partition("=")
            if not hasattr(settings, key):
                raise SystemExit(f"error: --set {item}: sim={name} has no setting {key!r}")
            old = getattr(settings, key)
            changes[key] = value if isinstance(old, str) else type(old)(value)
        settings = replace(settings, **changes)
        results = measure(settings, args.types, [e for e in args.experiments if e in EXPERIMENTS])
        if "getup_closed" in args.experiments:
            results["getup_closed"] = closed_loop_getups(name, [f"sim.{x}" for x in args.set], args.types, args.trials)
        if "kick_closed" in args.experiments:
            results["kick_closed"] = closed_loop_kicks(name, [f"sim.{x}" for x in args.set], args.types, args.trials)
        engines[name] = {"settings": asdict(settings), "results": results}
        log.info("== sim=%s\n%s\n", name, table(results))
    summ = summary(engines)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    write_json(out, {"engines": engines, "summary": summ})  # strict JSON: a figure with no finite value is null
    log.info("side by side:\n%s\n\nwritten to %s", side_by_side(summ), out)


if __name__ == "__main__":
    main()
