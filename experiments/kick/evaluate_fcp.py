"""mode=evaluate of FC Portugal's Kick_Motion for r0..r4 as it is, from the server trace's static
start (Zero_Bent_Knees, the ball where the trace's trainer put it, a 0.6 s wait: experiment=
fcp_kick_r<N>), as one multirun grid, beside the server's result. Needs ../shared. Results:
experiments/kick/fcp/r<N>/evaluation.json, the grid's summary.md, and a table on stdout (pasted
into experiments/kick/README.md).

    .venv/bin/python experiments/kick/evaluate_fcp.py [trials] [key=value ...] [--out NAME]

Extra ``key=value`` arguments go to every job (``sim=mujoco referee.penalty=off``: the calibrated
engine, without the 2019 rule's freeze, as the server's traces were made); ``--out NAME`` writes
to experiments/kick/NAME instead of fcp/.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT.parent / "shared"
args = sys.argv[1:]
OUT = ROOT / "experiments" / "kick" / "fcp"
if "--out" in args:
    k = args.index("--out")
    OUT = ROOT / "experiments" / "kick" / args[k + 1]
    del args[k:k + 2]
TRIALS = int(args[0]) if args and "=" not in args[0] else 20
EXTRA = [a for a in args if "=" in a]
NAO_LAB = str(ROOT / ".venv" / "bin" / "nao-lab")

subprocess.run([NAO_LAB, "-m", "mode=evaluate", "experiment=" + ",".join(f"fcp_kick_r{t}" for t in range(5)),
                f"evaluate.trials={TRIALS}", *EXTRA, f"hydra.sweep.dir={OUT}", "hydra.sweep.subdir=r${robot.type_id}"],
               check=True, cwd=ROOT, capture_output=True)
subprocess.run([NAO_LAB, "mode=summarise", f"summarise.dir={OUT}", f"hydra.run.dir={OUT / '.summarise'}"],
               check=True, cwd=ROOT, capture_output=True)
rows = []
for t in range(5):
    trace = json.loads((SHARED / "reference" / "simspark_traces" / f"r{t}_kick.json").read_text())
    e = json.loads((OUT / f"r{t}" / "evaluation.json").read_text())
    offset = e["task"]["ball_offset"]
    srv = trace["result"]
    rad = math.radians(srv["direction_deg"])
    rows.append(f"| r{t} | {offset[0]:.3f}, {offset[1]:.3f} | {srv['distance_m'] * math.cos(rad):.2f} / "
                f"{srv['distance_m'] * math.sin(rad):+.2f} | {srv['direction_deg']:+.1f} | {'yes' if srv['fell'] else 'no'} | "
                f"{e['distance_mean']:.2f} (best {e['distance_best']:.2f}) / {np.sign(e['direction_mean_deg'] or 0) * e['lateral_mean']:+.2f} | "
                f"{e['direction_mean_deg']:+.1f} | {100 * e['fall_rate']:.0f}% | {e['fouls_mean']:.2f} | {e['touch_slot_counts']} |")
print(f"| type | ball from right foot (m) | server dx / dy (m) | server dir (deg) | server fell | ours dx / dy (m), {TRIALS} trials | ours dir (deg) | ours falls | fouls/trial | first touch: slot -> trials |")
print("|---|---|---|---|---|---|---|---|---|---|")
print("\n".join(rows))
