"""How hard a kick hits: one noiseless episode of a kick file on sim=mujoco (the fitted contact),
the kicking foot's fastest front-face speed in the 4 cycles up to its touch of the ball, the
ball's top speed in the 3 cycles after, their ratio, and where the ball ends; beside the server's long kick's record (its left
foot 3.4 m/s, the ball 5.98 m/s: 1.76x, 5.24 m).

    .venv/bin/python experiments/kick/hit.py experiments/kick/best_kick.xml [more.xml ...]
"""

from __future__ import annotations

import sys

import numpy as np

from nao_lab.behaviours import xml_io
from nao_lab.config import preset
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.kick import KickSettings, TouchBy


def hit(path: str) -> dict:
    behaviour = xml_io.load(path)
    task = KickSettings(touch_by=TouchBy.kicking_foot)
    ev = SerialEvaluator(WorldSpec(0, preset("sim", "mujoco"), RefereeSettings(), ServerSettings(), task))
    env = ev.task.env
    sim = env.sim
    i = sim.box_names.index(task.kicking_foot)
    half = np.asarray(env.robot.body[task.kicking_foot].size) / 2
    toes, balls, touched = [], [], []
    step = env.step

    def watched(action):  # the episode's own step, with the front face and the ball recorded
        out = step(action)
        p = sim.last
        toes.append(p.box_pos[i] + p.box_rot[i] @ np.array([half[0], 0.0, 0.0]))
        balls.append(p.ball_pos.copy())
        touched.append(task.kicking_foot in sim.ball_contacts())
        return out

    env.step = watched
    try:
        out = ev.task.run(behaviour, seed=0)
    finally:
        ev.close()
    toe, ball = np.array(toes), np.array(balls)
    k = int(np.argmax(touched)) if any(touched) else None
    row = {"file": path, "dx": out.dx, "dy": out.dy, "fell": out.fell, "touched_by": out.touched_by}
    if k is not None and k >= 1:
        speed = np.linalg.norm(np.diff(toe[max(0, k - 4):k + 1], axis=0), axis=1) / sim.cycle
        row["foot_mps"] = float(speed.max())  # the fastest of the 4 cycles up to the touch (the server's: kick start to contact)
        after = np.linalg.norm(np.diff(ball[k:k + 4], axis=0), axis=1) / sim.cycle
        row["ball_mps"] = float(after.max())
        row["ratio"] = row["ball_mps"] / row["foot_mps"]
    return row


def main() -> None:
    print("the server's r0_kick_long: left foot 3.41 m/s, ball 5.98 m/s (1.76x), dx 5.24 m, standing")
    for path in sys.argv[1:]:
        r = hit(path)
        speeds = (f"right foot {r['foot_mps']:.2f} m/s, ball {r['ball_mps']:.2f} m/s ({r['ratio']:.2f}x)"
                  if "foot_mps" in r else "the kicking foot never met the ball")
        print(f"{r['file']}: {speeds}, dx {r['dx']:.2f} m, dy {r['dy']:+.2f} m, fell {r['fell']}, "
              f"first touch {r['touched_by'] or 'none'}")


if __name__ == "__main__":
    main()
