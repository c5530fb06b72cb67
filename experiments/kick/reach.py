"""How far can a kick go in our physics? Three figures behind experiments/kick/README.md:

1. the rolling ball's speed decay: time constant from the league server's kick traces (needs
   ../shared) and from our world (``nao_lab.fidelity.ball_decay_time``);
2. the fastest the right foot's front edge can move forward with the six leg joints each at
   its speed cap, the torso held (the largest |J_x| . speed caps over 3,000 random leg poses
   within the joint ranges): an upper bound, the joints cannot all help at once in a kick;
3. how far a ball launched at v m/s and elevation a degrees ends up here (flight, bounces at
   0.8, rolling), from 3 to 19 m/s.

    .venv/bin/python experiments/kick/reach.py
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pybullet as pb

from nao_lab.config import preset
from nao_lab.fidelity import ball_decay_time, load_trace
from nao_lab.robot import build_robot
from nao_lab.robot.kinematics import body_poses
from nao_lab.sim.pybullet_backend import PybulletBackend

SHARED = Path(__file__).resolve().parents[3] / "shared"


def server_decay() -> list[float]:
    out = []
    for t in range(5):
        trace = load_trace(t, "kick")
        out.append(ball_decay_time(trace.ball[trace.phase("kick_slot")[0]:]))
    return out


def foot_speed_bound(samples: int = 3000, seed: int = 0) -> float:
    robot = build_robot(0)
    leg = [i for i, n in enumerate(robot.joint_names) if n.startswith("rlj")]
    lo = np.array([robot.joints[i].lower for i in leg])
    hi = np.array([robot.joints[i].upper for i in leg])
    cap = np.array([robot.joints[i].max_speed for i in leg])
    half = np.asarray(robot.body["rfoot"].size) / 2
    edge = np.array([half[0], 0.0, -half[2]])  # front bottom edge (x forward)

    def tip(q):
        p, rot = body_poses(robot, q)["rfoot"]
        return p + rot @ edge

    rng = np.random.default_rng(seed)
    best = 0.0
    for _ in range(samples):
        q = np.zeros(len(robot.joint_names))
        q[leg] = rng.uniform(lo, hi)
        jx = []
        for i in leg:
            d = np.zeros_like(q)
            d[i] = 1e-5
            jx.append((tip(q + d)[0] - tip(q - d)[0]) / 2e-5)
        best = max(best, float(np.abs(jx) @ cap))
    return best


def launches() -> list[tuple[float, int, float]]:
    world = PybulletBackend(build_robot(0), preset("sim", "pybullet"), ball=True)
    out = []
    for v in (3.0, 5.0, 8.0, 12.0, 19.0):
        for deg in (0, 15, 30, 45):
            a = math.radians(deg)
            world.place_ball((0.0, 5.0, 0.042))
            spin = [0.0, v / 0.042, 0.0] if deg == 0 else [0.0, 0.0, 0.0]  # rolling, or thrown
            pb.resetBaseVelocity(world._ball, [v * math.cos(a), 0.0, v * math.sin(a)], spin, physicsClientId=world._client)
            pos, _ = world.roll_ball(0.01, 2000)
            out.append((v, deg, float(pos[0])))
    world.close()
    return out


if __name__ == "__main__":
    if SHARED.exists():
        print("server's rolling decay, types 0-4 (s):", " ".join(f"{d:.2f}" for d in server_decay()))
    print(f"right foot's front edge, forward, six joints at their caps, torso held: at most {foot_speed_bound():.2f} m/s")
    for v, deg, x in launches():
        print(f"ball launched at {v:.0f} m/s, {deg:2d} deg up: stops {x:.2f} m away")
