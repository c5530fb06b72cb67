"""Where the server's long kick (r0_kick_long) parts from ours, replayed open loop.

From 5 rows before the behaviour, the server's recorded speed commands are sent here (as ``make
fidelity``'s ``kick_long``), and the head and both feet are compared with the server's record row
by row (the feet from the monitor stream, every other row: the trace's ``lfoot_*``/``rfoot_*``,
the foot model's origin, 3.9 mm below our box centre when standing). Prints the rows around the
behaviour and the first row where the head or a foot is 2 cm off.

``--scan`` replays the kick (MuJoCo) over a grid of robot-ground contacts around the server's
(``sim.ground_robot_erp`` x0.5-2, ``_cfm`` x0.1-10, ``_slip`` x0.2-4) and the ball 5 mm nearer or
farther: the row the left (support) foot lands on after its flight (the server's: 73), the
ball's distance and direction, and whether the robot falls: how much the outcome hangs on them.

    .venv/bin/python experiments/kick/long_kick_replay.py [--sim mujoco pybullet]   # a few seconds
    .venv/bin/python experiments/kick/long_kick_replay.py --scan                    # about a minute
"""

from __future__ import annotations

import argparse
import csv
import itertools
from dataclasses import replace

import numpy as np

from nao_lab import fidelity as fi
from nao_lab.config import preset
from nao_lab.robot import build_robot
from nao_lab.sim.engines import make_backend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator

ROWS = 36  # rows compared: the behaviour (23) and the hit (row 86)
OFF = 0.02  # m: "parted"


def _start(settings, ball_dx: float = 0.0):
    """A world in the server's state 5 rows before the behaviour (as ``make fidelity``'s kick_long),
    the ball where the trainer put it, moved ``ball_dx`` along x: (simulator, trace, row, ball)."""
    trace = fi.load_trace(0, "kick_long")
    robot = build_robot(0)
    sim = Simulator(robot, make_backend(robot, settings, ball=True), RefereeSettings(penalty="off"), ServerSettings())
    first = trace.phase("kick_slot")[0] - 5
    sim.start_from(fi.state_at(trace, first), realised=trace.cmd[first - 2], in_flight=trace.cmd[first - 1])
    ball0 = trace.ball[first] + np.array([ball_dx, 0.0, 0.0])
    sim.backend.place_ball(tuple(ball0))
    return sim, trace, first, ball0


def compare(engine: str) -> None:
    rows = list(csv.DictReader((fi.TRACES / "r0_kick_long.csv").open()))
    sim, trace, first, _ = _start(preset("sim", engine))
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


GRID = {"ground_robot_erp": (0.2, 0.4, 0.8), "ground_robot_cfm": (1e-5, 1e-4, 1e-3),
        "ground_robot_slip": (1e-3, 5e-3, 2e-2)}  # the server's mix in the middle
FLIGHT = 69  # the server's left foot is off the ground in rows 69-72 (its toe pushes off until 68)
BALL_SHIFTS = (-0.005, 0.005)  # m along x: the ball nearer / farther, the server's contact


def kick(settings, ball_dx: float = 0.0) -> tuple[int | None, float, float, bool]:
    """The long kick open loop to the trace's end: (landing row, distance m, direction deg, fell)."""
    sim, trace, first, ball0 = _start(settings, ball_dx)
    landed, flight = None, False
    for row in range(first, len(trace.cmd) - 1):
        p = sim.step(trace.cmd[row])
        touching = "lfoot" in p.frp
        flight = flight or (row + 1 >= FLIGHT and not touching)
        if landed is None and flight and touching:
            landed = row + 1
    d = p.ball_pos[:2] - ball0[:2]
    sim.close()
    return landed, float(np.hypot(*d)), float(np.degrees(np.arctan2(d[1], d[0]))), bool(p.head_pos[2] < 0.3)


def scan() -> None:
    base = preset("sim", "mujoco")
    print("sim=mujoco: robot-ground ERP, CFM, slip; ball shift mm: left foot lands at row, distance m, "
          "direction deg, fell (the server: row 73, 5.28 m, -7 deg, stands)")
    cases = [dict(zip(GRID, v)) for v in itertools.product(*GRID.values())]
    cases = [(c, 0.0) for c in cases] + [({}, dx) for dx in BALL_SHIFTS]
    for keys, dx in cases:
        s = replace(base, **keys)
        landed, dist, direction, fell = kick(s, dx)
        print(f"  {s.ground_robot_erp:g} {s.ground_robot_cfm:g} {s.ground_robot_slip:g}; {1000 * dx:+.0f}: "
              f"{landed}, {dist:.2f} m, {direction:+.0f} deg, {'falls' if fell else 'stands'}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim", nargs="+", default=["mujoco", "pybullet"])
    ap.add_argument("--scan", action="store_true", help="the outcome over robot-ground contacts near the server's")
    args = ap.parse_args()
    if args.scan:
        scan()
        return
    for engine in args.sim:
        compare(engine)


if __name__ == "__main__":
    main()
