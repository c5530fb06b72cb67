"""Print the kick experiments' tables (Markdown) from the committed runs and evaluations: Table 6.1's
rows (pybullet) and the kicks on the calibrated MuJoCo contact (issue 15).

    .venv/bin/python experiments/kick/report.py

Reads the runs in RUNS (generations.csv, summary.json) and the evaluations in EVALUATIONS (evaluation.json).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _json(path: Path) -> dict | None:
    return json.loads(path.read_text()) if path.exists() else None


def _row(label: str, f: dict, extra: str) -> str:
    margins = "| | |"
    if f.get("sway_mean_deg") is not None:  # records from before the margins lack them
        margins = f"| {f['penetration_max_mm']:.1f} | {f['sway_mean_deg']:.0f} |"
    return (f"| {label} | 3 | {f['distance_mean']:.2f} (best {f['distance_best']:.2f}, SEM {f['distance_sem']:.2f}) | "
            f"{f['lateral_mean']:.2f} | {f['direction_mean_deg']:+.1f} | {100 * f['fall_rate']:.0f}% | {f['fouls_mean']:.2f} "
            f"{margins} {f['touch_slot_counts']} | {extra} |")


# the runs (directory, experiment) and the committed kicks' evaluations (directory, label)
RUNS = (("run_kick_cma", "kick_cma"), ("run_kick_cma_margin", "kick_cma_margin"), ("run_kick_cma_noisy", "kick_cma_noisy"))
EVALUATIONS = (("evaluation_best_kick_cma", "best_kick_cma.xml (kick_cma)"),
               ("evaluation_best_kick_cma_1000", "best_kick_cma.xml, seed 5000"),
               ("evaluation_best_kick_cma_bounce08", "best_kick_cma.xml, sim.ball_robot_bounce=0.8"),
               ("evaluation_best_kick", "best_kick_pybullet.xml (kick_cma_noisy, committed)"),
               ("evaluation_best_kick_1000", "best_kick_pybullet.xml, seed 5000"),
               ("evaluation_best_kick_bounce08", "best_kick_pybullet.xml, sim.ball_robot_bounce=0.8"))


def table_6_1() -> str:
    lines = ["| | slots | distance dx, m | lateral abs(dy), m | direction, deg | falls | fouls/trial | deepest penetration, mm "
             "| mean largest tilt, deg | first touch: slot -> trials | generations, wall time |",
             "|---|---|---|---|---|---|---|---|---|---|---|",
             "| dissertation (Table 6.1) | 3 (2 used) | > 18 | straight | | | 0 | | | 2 of the 3 slots used (pull back, swing) "
             "| 1488 gens, 10 trials each |"]
    notes = []
    for folder, experiment in RUNS:
        run = HERE / folder
        s = _json(run / "summary.json")
        if s is None:
            lines.append(f"| ({folder}/summary.json is missing) | | | | | | | | | | |")
            continue
        with (run / "generations.csv").open() as fh:
            rows = list(csv.DictReader(fh))
        lines.append(_row(f"nao-lab {experiment}, summary ({s['result']}, {s['trials']} fresh trials)", s,
                          f"{s['total_generations']} gens ({s['evaluations']} episodes), {s['wall_time'] / 60:.0f} min"))
        best = max(rows, key=lambda r: float(r["best"])) if rows else None
        if best:
            notes.append(f"{experiment}: best generation fitness {float(best['best']):.3f} (eq. 6.3 minus penalties) at "
                         f"generation {best['generation']} of {len(rows)}.")
    for folder, label in EVALUATIONS:
        ev = _json(HERE / folder / "evaluation.json")
        if ev:
            lines.append(_row(f"{label}, mode=evaluate ({ev['trials']} trials)", ev, ""))
    return "\n".join(lines + [""] + notes)


# issue 15: on sim=mujoco with the fitted ball contact, the kicking foot's touch only, 1 cm ball noise
MUJOCO_RUNS = (("run_kick_mujoco", "kick_mujoco (eq. 6.3)"), ("run_kick_mujoco_linear", "kick_mujoco_linear (6.3 + 0.1/m)"),
               ("run_kick_mujoco_far", "kick_mujoco_far (stage two, 6.3 + 0.3/m)"),
               ("run_kick_mujoco_slots4", "kick_mujoco_slots4 (stage three, 4 slots, 6.3 + 0.2/m)"))
MUJOCO_EVALUATIONS = (("evaluation_kick_mujoco_1000", "kick_mujoco's result"),
                      ("evaluation_kick_mujoco_linear_1000", "kick_mujoco_linear's result"),
                      ("evaluation_kick_mujoco_far_1000", "kick_mujoco_far's result"),
                      ("evaluation_best_kick_mujoco_1000", "best_kick_pybullet.xml (pybullet's kick) on MuJoCo"),
                      ("evaluation_r0_kick_long_1000_nofreeze", "r0_kick_long.xml (the server's), no freeze"))


def _row_mujoco(label: str, f: dict, extra: str) -> str:
    return (f"| {label} | {f['distance_mean']:.2f} (best {f['distance_best']:.2f}, SEM {f['distance_sem']:.2f}) | "
            f"{f['lateral_mean']:.2f} | {f['direction_mean_deg']:+.1f} | {100 * f['fall_rate']:.1f}% | {f['fouls_mean']:.2f} | "
            f"{f['penetration_max_mm']:.1f} | {f['touched_by_counts']} | {f['touch_slot_counts']} | {extra} |")


def table_mujoco() -> str:
    lines = ["| sim=mujoco, fitted contact | distance dx, m | lateral abs(dy), m | direction, deg | falls | fouls/trial "
             "| deepest penetration, mm | first touch by | first touch: slot -> trials | generations, wall time |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for folder, label in MUJOCO_RUNS:
        s = _json(HERE / folder / "summary.json")
        if s:
            lines.append(_row_mujoco(f"{label}, summary ({s['result']}, {s['trials']} fresh trials)", s,
                                     f"{s['total_generations']} gens ({s['evaluations']} episodes), {s['wall_time'] / 60:.0f} min"))
    for folder, label in MUJOCO_EVALUATIONS:
        ev = _json(HERE / folder / "evaluation.json")
        if ev:
            lines.append(_row_mujoco(f"{label}, mode=evaluate ({ev['trials']} trials)", ev, ""))
    return "\n".join(lines)


if __name__ == "__main__":
    print(table_6_1())
    print()
    print(table_mujoco())
