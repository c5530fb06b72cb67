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
  distance and direction.

Writes ``bench/fidelity.json`` and prints a table. ``--sim pybullet_fast`` and setting
overrides (``--set lateral_friction=2``) measure other settings.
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

from nao_lab.robot import build_robot
from nao_lab.robot.kinematics import axis_angle, body_poses, lowest_point
from nao_lab.robot.model import RobotModel
from nao_lab.sim.backend import StartState
from nao_lab.sim.engines import make_backend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator

log = logging.getLogger("nao_lab.fidelity")
ROOT = Path(__file__).resolve().parent.parent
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


def ball_decay_time(ball: np.ndarray, cycle: float = 0.02) -> float:
    """Time constant (s) of a rolling ball's speed, v ~ exp(-t / tau): a log-linear fit over
    the cycles after its fastest, while it is slower than 80% of that and faster than 0.2 m/s
    (the contact's start and the last creep left out). NaN if it never rolled."""
    v = np.linalg.norm(np.diff(ball[:, :2], axis=0), axis=1) / cycle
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
    return {"server_ball_decay_s": ball_decay_time(trace.ball[first + 5:]),
            "ours_ball_decay_s": ball_decay_time(ours["ball"][5:]),
            "server_distance_m": server[0], "server_direction_deg": server[1],
            "ours_distance_m": mine[0], "ours_direction_deg": mine[1],
            "distance_ratio": mine[0] / server[0] if server[0] > 0 else float("nan"),
            "server_fell": bool(trace.head[end, 2] < 0.3), "ours_fell": bool(ours["head"][-1, 2] < 0.3)}


EXPERIMENTS = {"stand": fidelity_stand, "sweep": fidelity_sweep, "getup_back": fidelity_getup,
               "getup_front": fidelity_getup, "kick": fidelity_kick}


def measure(settings, types=range(5), experiments=tuple(EXPERIMENTS), folder: Path = TRACES) -> dict:
    results: dict = {}
    for t in types:
        robot = build_robot(t)
        sim = Simulator(robot, make_backend(robot, settings, ball=True),
                        RefereeSettings(penalty="off"), ServerSettings())
        for name in experiments:
            results.setdefault(name, {})[f"r{t}"] = EXPERIMENTS[name](sim, load_trace(t, name, folder))
        sim.close()
    return results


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
    if "kick" in results:
        lines.append("kick from ZBK (distance m, direction deg; ours / server):")
        for k, v in results["kick"].items():
            lines.append(f"  {k}: {v['ours_distance_m']:.2f} / {v['server_distance_m']:.2f} m (ratio {v['distance_ratio']:.2f}), "
                         f"{v['ours_direction_deg']:+.0f} / {v['server_direction_deg']:+.0f} deg, fell {v['ours_fell']}/{v['server_fell']}, "
                         f"rolling decay {v['ours_ball_decay_s']:.2f} / {v['server_ball_decay_s']:.2f} s")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    from nao_lab.config import preset

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", default="pybullet", help="sim preset (conf/sim/<name>.yaml)")
    parser.add_argument("--set", nargs="*", default=[], help="setting overrides, e.g. lateral_friction=2 grip=200")
    parser.add_argument("--types", nargs="*", type=int, default=list(range(5)))
    parser.add_argument("--experiments", nargs="*", default=list(EXPERIMENTS))
    parser.add_argument("--out", default=str(ROOT / "bench" / "fidelity.json"))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    if not TRACES.exists():
        raise SystemExit(f"error: {TRACES} is absent; make fidelity needs the shared reference traces")
    settings = preset("sim", args.sim)
    changes = {}
    for item in args.set:
        key, _, value = item.partition("=")
        changes[key] = type(getattr(settings, key))(value) if not isinstance(getattr(settings, key), str) else value
    settings = replace(settings, **changes)
    results = measure(settings, args.types, args.experiments)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"sim": args.sim, "settings": asdict(settings), "results": results}, indent=2))
    log.info("%s\n\nwritten to %s", table(results), out)


if __name__ == "__main__":
    main()
