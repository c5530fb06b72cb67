"""Where the server's long kick (r0_kick_long) parts from ours, replayed open loop.

From 5 rows before the behaviour, the server's recorded speed commands are sent here (as ``make
fidelity``'s ``kick_long``), and the head and both feet are compared with the server's record row
by row (the feet from the monitor stream, every other row: the trace's ``lfoot_*``/``rfoot_*``,
the foot model's origin, 3.9 mm below our box centre when standing). Prints the rows around the
behaviour and the first row where the head or a foot is 2 cm off.

    .venv/bin/python experiments/kick/long_kick_replay.py [--sim mujoco pybullet]   # a few seconds
"""

from __future__ import annotations

import argparse
import csv

import numpy as np

from nao_lab import fidelity as fi
from nao_lab.config import preset
from nao_lab.robot import build_robot
from nao_lab.sim.engines import make_backend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator

ROWS = 36  # rows compared: the behaviour (23) and the hit (row 86)
OFF = 0.02  # m: "parted"


def compare(engine: str) -> None:
    rows = list(csv.DictReader((fi.TRACES / "r0_kick_long.csv").open()))
    trace = fi.load_trace(0, "kick_long")
    robot = build_robot(0)
    sim = Simulator(robot, make_backend(robot, preset("sim", engine), ball=True), RefereeSettings(penalty="off"),
                    ServerSettings())
    first = trace.phase("kick_slot")[0] - 5
    sim.start_from(fi.state_at(trace, first), realised=trace.cmd[first - 2], in_flight=trace.cmd[first - 1])
    sim.backend.place_ball(tuple(trace.ball[first]))
    feet = {f: sim.box_names.index(f) for f in ("lfoot", "rfoot")}
    standing = {f: sim.last.box_pos[i].copy() for f, i in feet.items()}
    server_standing = {f: np.array([float(rows[first][f"{f}_{a}_m"] or rows[first + 1][f"{f}_{a}_m"]) for a in "xyz"])
                       for f in feet}
    print(f"sim={engine}: row, head z ours/server, left foot x z ours/server (relative to standing), "
          f"right foot z, behaviour slot")
    parted = None
    for row in range(first, first + ROWS):
        p = sim.step(trace.cmd[row])
        r = rows[row + 1]
        head = (p.head_pos[2], float(r["head_z_m"]))
        line = f"  {row + 1:3d}  head {head[0]:.3f}/{head[1]:.3f}"
        off = abs(head[0] - head[1]) > OFF
        for f, i in feet.items():
            ours = p.box_pos[i] - standing[f]
            if r[f"{f}_x_m"]:
                srv = np.array([float(r[f"{f}_{a}_m"]) for a in "xyz"]) - server_standing[f]
                line += f"  {f[0]} {ours[0]:+.3f} {ours[2]:+.3f}/{srv[0]:+.3f} {srv[2]:+.3f}"
                off = off or bool(np.max(np.abs(ours - srv)) > OFF)
            else:
                line += f"  {f[0]} {ours[0]:+.3f} {ours[2]:+.3f}/   -      -  "
        print(line + f"  slot {r['slot'] or '-'}")
        if off and parted is None:
            parted = row + 1
    print(f"  first row {OFF * 100:.0f} cm off: {parted}; behaviour rows {trace.phase('kick_slot')}, "
          f"the server's hit at row {trace.meta['result']['first_ball_motion_row']}")
    sim.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim", nargs="+", default=["mujoco", "pybullet"])
    for engine in ap.parse_args().sim:
        compare(engine)


if __name__ == "__main__":
    main()
