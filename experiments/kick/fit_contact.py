"""Fit the ball-robot contact of each engine to the league server's shots at the robot's foot.

The server's calibration (``../shared/reference/simspark_traces/r0_ball_contact.json``, "foot"):
the ball rolled at the standing type-0 robot's right foot at 1, 2, 4 and 8 m/s, and its rebound
speed. ``nao_lab.fidelity.foot_shots`` repeats each shot here; this script searches the engine's
ball-robot settings for the rebounds nearest the server's:

- MuJoCo (``sim=mujoco``, contacts=ode): ERP, CFM, slip and bounce of the ball-robot pair, a
  seeded random search (log-uniform CFM and slip), scored by the largest relative rebound error
  of the shots above the ball's minimum bounce speed (2, 4, 8 m/s: the shots a kick's contact is
  like; the 1 m/s shot, which does not bounce on the server, is reported beside it);
- pybullet (``sim=pybullet``): ``ball_robot_bounce`` on a grid (its rigid contacts have no softness to fit).

Of the candidates whose rebounds are all within 5% (``TOLERANCE``), the fit is the one nearest
the server's own parameters (the first candidate: the server's mix for MuJoCo, bounce 0 for
pybullet), so it moves the contact no further than the shots ask.

Writes ``experiments/kick/contact_fit.json`` (every candidate's errors, the best per engine) and
prints the best. The chosen values are set in ``conf/sim/<engine>.yaml`` by hand, where their
comment cites this file: the config stays the one home of the setting.

    .venv/bin/python experiments/kick/fit_contact.py [--samples 1500]   # about 1 minute
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from nao_lab.config import preset
from nao_lab.fidelity import TRACES, _rest_height, foot_shots, rebound_errors
from nao_lab.robot import build_robot
from nao_lab.sim.engines import make_backend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator

HERE = Path(__file__).resolve().parent
BOUNCING = slice(1, None)  # the shots at 2, 4, 8 m/s: above the 0.8 m/s minimum bounce speed


def shots(settings, ref: dict) -> list[dict]:
    robot = build_robot(0)
    sim = Simulator(robot, make_backend(robot, settings, ball=True), RefereeSettings(penalty="off"), ServerSettings())
    try:
        sim.reset("standing_bent_knees")
        return foot_shots(sim, ref, _rest_height(sim))
    finally:
        sim.close()


def scored(settings, ref: dict, keys: tuple[str, ...]) -> dict:
    out = shots(settings, ref)
    errors = rebound_errors(out)
    return {**{k: getattr(settings, k) for k in keys}, "errors": [round(e, 4) for e in errors],
            "score": round(max(abs(e) for e in errors[BOUNCING]), 4), "rebound_mps": [round(s["rebound_mps"][0], 4) for s in out]}


def fit_mujoco(ref: dict, samples: int, seed: int) -> list[dict]:
    base = preset("sim", "mujoco")
    keys = ("ball_robot_erp", "ball_robot_cfm", "ball_robot_slip", "ball_robot_bounce")
    defaults = replace(base, **type(base).BEFORE)  # the server's own mix of the two surfaces
    rows = [{**scored(defaults, ref, keys), "note": "the server's mix"}]
    rng = np.random.default_rng(seed)
    for _ in range(samples):
        s = replace(base, ball_robot_erp=float(rng.uniform(0.05, 0.95)), ball_robot_cfm=float(10 ** rng.uniform(-4, -0.7)),
                    ball_robot_slip=float(10 ** rng.uniform(-3, 0.5)), ball_robot_bounce=float(rng.uniform(0.3, 1.0)))
        rows.append(scored(s, ref, keys))
    return rows


def fit_pybullet(ref: dict) -> list[dict]:
    base = preset("sim", "pybullet")
    return [scored(replace(base, ball_robot_bounce=round(float(b), 2)), ref, ("ball_robot_bounce",))
            for b in np.arange(0.0, 1.0001, 0.05)]


TOLERANCE = 0.05  # candidates whose rebounds are all within 5% of the server's are equally good fits


def _away(row: dict, server: dict) -> float:
    """How far a candidate is from the server's own parameters: ERP and bounce in units of 0.5,
    CFM and slip in decades."""
    d = 0.0
    for k, v in server.items():
        if k not in row:
            continue
        d += (math.log10(row[k] / v) if k.endswith(("cfm", "slip")) else (row[k] - v) / 0.5) ** 2
    return d


def choose(rows: list[dict]) -> dict:
    """The fit: among candidates within ``TOLERANCE`` the one nearest the server's own parameters
    (rows[0]), so the fit moves the contact no further than the shots ask; else the best score."""
    good = [r for r in rows if math.isfinite(r["score"]) and r["score"] <= TOLERANCE]
    if not good:
        return min(rows, key=lambda r: r["score"] if math.isfinite(r["score"]) else math.inf)
    server = {k: v for k, v in rows[0].items() if k.startswith("ball_robot_")}
    return min(good, key=lambda r: _away(r, server))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1500, help="MuJoCo candidates")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--engines", nargs="+", default=["mujoco", "pybullet"])
    args = ap.parse_args()
    ref = json.loads((TRACES / "r0_ball_contact.json").read_text())
    result: dict = {"shots_mps": [r["v_shot_mps"] for r in ref["foot"]],
                    "server_rebound_mps": [r["rebound_mps"] for r in ref["foot"]],
                    "score": "largest |rebound / server's - 1| of the 2, 4, 8 m/s shots"}
    for engine in args.engines:
        rows = fit_mujoco(ref, args.samples, args.seed) if engine == "mujoco" else fit_pybullet(ref)
        best = choose(rows)
        result[engine] = {"best": best, "current": rows[0] if engine == "mujoco" else None, "candidates": rows}
        print(f"{engine}: best {json.dumps(best)}")
    (HERE / "contact_fit.json").write_text(json.dumps(result))
    print(f"written to {HERE / 'contact_fit.json'}")


if __name__ == "__main__":
    main()
