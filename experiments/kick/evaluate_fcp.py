"""mode=evaluate of FC Portugal's Kick_Motion for r0..r4 as it is, from the server trace's static
start (Zero_Bent_Knees, the ball where the trace's trainer put it, a 0.6 s wait), beside the
server's result. Needs ../shared. Results: experiments/kick/fcp/r<N>/evaluation.json and a
table on stdout (pasted into experiments/kick/README.md).

    .venv/bin/python experiments/kick/evaluate_fcp.py [trials]
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

from nao_lab.robot import build_robot
from nao_lab.robot.kinematics import body_poses
from nao_lab.sim.poses import named_joint_angles

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"
TRIALS = int(sys.argv[1]) if len(sys.argv) > 1 else 20


def foot_offset(robot_type: int, head_offset: list[float]) -> list[float]:
    """The trace gives the ball relative to the head; the task wants it relative to the right foot."""
    robot = build_robot(robot_type)
    poses = body_poses(robot, named_joint_angles(robot, "bent_knees"))
    d = poses["head"][0] - poses["rfoot"][0]
    return [round(head_offset[0] + d[0], 4), round(head_offset[1] + d[1], 4)]


rows = []
for t in range(5):
    trace = json.loads((SHARED / "reference" / "simspark_traces" / f"r{t}_kick.json").read_text())
    offset = foot_offset(t, trace["notes"]["ball_offset_from_head_xy"])
    out = ROOT / "experiments" / "kick" / "fcp" / f"r{t}"
    cmd = [str(ROOT / ".venv" / "bin" / "nao-lab"), "mode=evaluate", "task=kick", f"robot=nao{t}",
           f"behaviour.file={SHARED / 'fcp' / 'behaviors' / 'slot' / f'r{t}' / 'Kick_Motion.xml'}",
           "behaviour.profile=linear", f"task.ball_offset=[{offset[0]},{offset[1]}]", "task.settle_time=0.6",
           f"evaluate.trials={TRIALS}", f"hydra.run.dir={out}"]
    subprocess.run(cmd, check=True, cwd=ROOT, capture_output=True)
    e = json.loads((out / "evaluation.json").read_text())
    srv = trace["result"]
    rad = math.radians(srv["direction_deg"])
    rows.append(f"| r{t} | {offset[0]:.3f}, {offset[1]:.3f} | {srv['distance_m'] * math.cos(rad):.2f} / "
                f"{srv['distance_m'] * math.sin(rad):+.2f} | {srv['direction_deg']:+.1f} | {'yes' if srv['fell'] else 'no'} | "
                f"{e['distance_mean']:.2f} (best {e['distance_best']:.2f}) / {np.sign(e['direction_mean_deg'] or 0) * e['lateral_mean']:+.2f} | "
                f"{e['direction_mean_deg']:+.1f} | {100 * e['fall_rate']:.0f}% | {e['fouls_mean']:.2f} | {e['touch_slot_counts']} |")
print(f"| type | ball from right foot (m) | server dx / dy (m) | server dir (deg) | server fell | ours dx / dy (m), {TRIALS} trials | ours dir (deg) | ours falls | fouls/trial | first touch: slot -> trials |")
print("|---|---|---|---|---|---|---|---|---|---|")
print("\n".join(rows))
