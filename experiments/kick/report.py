"""Print the kick experiment's Table 6.1 row (Markdown) from the committed run and evaluation.

    .venv/bin/python experiments/kick/report.py

Reads run_kick_cma/ (generations.csv, summary.json) and evaluation_best_kick/evaluation.json.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _json(path: Path) -> dict | None:
    return json.loads(path.read_text()) if path.exists() else None


def _row(label: str, f: dict, extra: str) -> str:
    return (f"| {label} | 3 | {f['distance_mean']:.2f} (best {f['distance_best']:.2f}, SEM {f['distance_sem']:.2f}) | "
            f"{f['lateral_mean']:.2f} | {f['direction_mean_deg']:+.1f} | {100 * f['fall_rate']:.0f}% | {f['fouls_mean']:.2f} | "
            f"{f['touch_slot_counts']} | {extra} |")


def table_6_1() -> str:
    run = HERE / "run_kick_cma"
    s = _json(run / "summary.json")
    lines = ["| | slots | distance dx, m | lateral abs(dy), m | direction, deg | falls | fouls/trial | first touch: slot -> trials | generations, wall time |",
             "|---|---|---|---|---|---|---|---|---|",
             "| dissertation (Table 6.1) | 3 (2 used) | > 18 | straight | | | 0 | 2 of the 3 slots used (pull back, swing) | 1488 gens, 10 trials each |"]
    if s is None:
        return "\n".join(lines + ["| (run_kick_cma/summary.json is missing) | | | | | | | | |"])
    with (run / "generations.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    lines.append(_row(f"nao-lab kick_cma, summary ({s['result']}, {s['trials']} fresh trials)", s,
                      f"{s['total_generations']} gens ({s['evaluations']} episodes), {s['wall_time'] / 60:.0f} min"))
    ev = _json(HERE / "evaluation_best_kick" / "evaluation.json")
    if ev:
        lines.append(_row(f"best_kick.xml, mode=evaluate ({ev['trials']} trials)", ev, ""))
    best = max(rows, key=lambda r: float(r["best"])) if rows else None
    if best:
        lines.append(f"\nBest generation mean fitness {float(best['best']):.3f} (eq. 6.3 minus penalties) at generation "
                     f"{best['generation']} of {len(rows)}.")
    return "\n".join(lines)


if __name__ == "__main__":
    print(table_6_1())
