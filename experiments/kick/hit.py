"""How hard a kick hits: one noiseless episode of a kick file as mode=evaluate plays it (the world and
task its file records: MuJoCo's fitted contact, a walk-in kick's walk and switch),
the kicking foot's fastest front-face speed in the 4 cycles up to its touch of the ball, the
ball's top speed in the 3 cycles after, their ratio, and where the ball ends; beside the server's long kick's record (its left
foot 3.4 m/s, the ball 5.98 m/s: 1.76x, 5.24 m).

    .venv/bin/python experiments/kick/hit.py experiments/kick/best_kick.xml [more.xml ...]
"""

from __future__ import annotations

import sys

import numpy as np
from hydra import compose, initialize_config_dir

from nao_lab.config import register
from nao_lab.optimisers.evaluator import SerialEvaluator
from nao_lab.paths import CONF_DIR
from nao_lab.played import played_world

NOISELESS = ["evaluate.noise_joint=0", "evaluate.noise_command=0", "evaluate.beam_noise_xy=0", "evaluate.beam_noise_angle=0",
             "task.ball_noise=0"]


def hit(path: str) -> dict:
    """One noiseless episode of ``path`` as ``mode=evaluate`` plays it (the file's recorded world and
    task: its contact settings, a walk-in kick's walk and switch), watched each cycle."""
    register()  # the config's schemas, as the CLI registers them
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["mode=evaluate", "task=kick", "sim=mujoco", f"behaviour.file={path}",
                                                          *NOISELESS])
    cfg, spec, behaviour = played_world(cfg, "evaluate")
    ev = SerialEvaluator(spec)
    env, task = ev.task.env, spec.task
    sim = env.sim
    i = sim.box_names.index(task.kicking_foot)
    half = np.asarray(env.robot.body[task.kicking_foot].size) / 2
    toes, balls, touched = [], [], []
    drive = env.drive

    def watched(action):  # the episode's own cycle, with the front face and the ball recorded
        out = drive(action)
        p = sim.last
        toes.append(p.box_pos[i] + p.box_rot[i] @ np.array([half[0], 0.0, 0.0]))
        balls.append(p.ball_pos.copy())
        touched.append(task.kicking_foot in sim.ball_contacts())
        return out

    env.drive = watched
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
