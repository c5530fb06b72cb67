"""Print the get-up experiment tables (Markdown) from the committed run and evaluation files.

    .venv/bin/python experiments/getup/report.py

Reads run_getup_a/ and the later stages' runs (generations.csv, summary.json), the
evaluation_*/ folders of the committed get-ups (evaluation.json) and
fcp/r<N>_<file>/evaluation.json; the league server's outcomes come from
../shared/reference/simspark_traces/summary.json when it is there.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
SERVER = HERE.parent.parent.parent / "shared" / "reference" / "simspark_traces" / "summary.json"


def _json(path: Path) -> dict | None:
    return json.loads(path.read_text()) if path.exists() else None


# later stages: (run directory, experiment); then the committed files' evaluations
STAGES = (("run_getup_a_robust", "getup_a_robust"), ("run_getup_a_margin", "getup_a_margin"),
          ("run_getup_a_margin2", "getup_a_margin2"), ("run_getup_a_margin3", "getup_a_margin3"),
          ("run_getup_a_margin4", "getup_a_margin4"), ("run_getup_a_margin5", "getup_a_margin5"))
EVALUATIONS = (("evaluation_best_getup_a_robust", "best_getup_a_robust.xml (stage two)"),
               ("evaluation_best_getup_a_margin", "best_getup_a_margin.xml (stage three)"),
               ("evaluation_best_getup_a_margin_hold1", "best_getup_a_margin.xml, task.stand_hold=1.0, seed 1001"),
               ("evaluation_best_getup_a_margin2", "best_getup_a_margin2.xml (stage four)"),
               ("evaluation_best_getup_a_margin2_hold1", "best_getup_a_margin2.xml, task.stand_hold=1.0, seed 1001"),
               ("evaluation_best_getup_a_margin2_1000", "best_getup_a_margin2.xml, seed 5000"),
               ("evaluation_best_getup_a_margin2_1000_seed6000", "best_getup_a_margin2.xml, seed 6000"),
               ("evaluation_best_getup_a_direct", "best_getup_a.xml (stage six, committed)"),
               ("evaluation_best_getup_a_direct_hold1", "best_getup_a.xml, task.stand_hold=1.0, seed 1001"),
               ("evaluation_best_getup_a_direct_1000", "best_getup_a.xml, seed 5000"),
               ("evaluation_best_getup_a_direct_1000_seed6000", "best_getup_a.xml, seed 6000"),
               ("evaluation_best_getup_a", "best_getup_a.xml (stage six, committed)"),
               ("evaluation_best_getup_a_hold1", "best_getup_a.xml, task.stand_hold=1.0, seed 1001"),
               ("evaluation_best_getup_a_1000", "best_getup_a.xml, seed 5000"),
               ("evaluation_best_getup_a_1000_seed6000", "best_getup_a.xml, seed 6000"),
               ("evaluation_stage7_1000", "run_getup_a_margin5/result.xml (stage seven, not committed), seed 5000"),
               ("evaluation_stage7_1000_seed6000", "run_getup_a_margin5/result.xml, seed 6000"))


def _fouls(f: dict) -> str:
    """Fouls per trial, and per trial that stood where the record has it (newer records)."""
    if f.get("fouls_mean_stood") is None:
        return f"{f['fouls_mean']:.3f}"
    return f"{f['fouls_mean']:.3f} ({f['fouls_mean_stood']:.3f} when stood)"


def table_5_1() -> str:
    run = HERE / "run_getup_a"
    s = _json(run / "summary.json")
    ev = _json(HERE / "evaluation_best_getup_a_stage1" / "evaluation.json")
    if s is None:
        return "(run_getup_a/summary.json is missing)"
    with (run / "generations.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    first_wall = next((float(r["wall_time"]) for r in rows if float(r["success_rate"]) > 0), None)
    lines = ["| | slots | success | duration | 1st success gen | best solution gen | total gens | fouls/trial | wall time |",
             "|---|---|---|---|---|---|---|---|---|",
             "| dissertation Getup A | 5 | > 99% | 1.715 s | 18 | 1506 | 2750 | 0 | (days, SimSpark) |"]
    lo, hi = s["success_ci95"]
    dur = f"{s['duration_mean']:.3f} s" if s["duration_mean"] else "-"
    lines.append(f"| nao-lab getup_a (summary, {s.get('evaluations', '?')} evaluations) | 5 | {100 * s['success_rate']:.1f}% "
                 f"(95% CI {100 * lo:.1f}-{100 * hi:.1f}%) | {dur} | {s['first_success_generation']} "
                 f"({first_wall:.0f} s) | {s['best_generation']} | {s['total_generations']} | {s['fouls_mean']:.2f} | {s['wall_time'] / 60:.0f} min |")
    if ev:
        lo, hi = ev["success_ci95"]
        dur = f"{ev['duration_mean']:.3f} s" if ev["duration_mean"] else "-"
        lines.append(f"| stage 1 best (best_getup_a_stage1.xml), mode=evaluate ({ev['trials']} trials) | 5 | {100 * ev['success_rate']:.1f}% "
                     f"(95% CI {100 * lo:.1f}-{100 * hi:.1f}%) | {dur} | | | | {ev['fouls_mean']:.2f} | |")
    for run_name, experiment in STAGES:
        r = _json(HERE / run_name / "summary.json")
        if not r:
            continue
        for label, f in ((f"{experiment} result ({r['result']}), summary", r),
                         (f"{experiment} best candidate, summary", r.get("best_figures"))):
            if not f:
                continue
            lo, hi = f["success_ci95"]
            dur = f"{f['duration_mean']:.3f} s" if f["duration_mean"] else "-"
            lines.append(f"| {label} ({f['trials']} trials) | 5 | {100 * f['success_rate']:.1f}% (95% CI {100 * lo:.1f}-{100 * hi:.1f}%) "
                         f"| {dur} | {r['first_success_generation']} | {r['best_generation']} | {r['total_generations']} "
                         f"| {_fouls(f)} | {r['wall_time'] / 60:.0f} min |")
    for folder, label in EVALUATIONS:
        ev = _json(HERE / folder / "evaluation.json")
        if ev:
            lo, hi = ev["success_ci95"]
            dur = f"{ev['duration_mean']:.3f} s" if ev["duration_mean"] else "-"
            move = ev.get("task", {}).get("after_move", "direct")  # records before task.after_move moved directly
            lines.append(f"| {label}, {move} after move, mode=evaluate ({ev['trials']} trials) | 5 | {100 * ev['success_rate']:.1f}% "
                         f"(95% CI {100 * lo:.1f}-{100 * hi:.1f}%) | {dur} | | | | {_fouls(ev)} | |")
    return "\n".join(lines)


def _cell(ev: dict | None) -> str:
    if ev is None:
        return "(not run)"
    lo, hi = ev["success_ci95"]
    dur = f", {ev['duration_mean']:.2f} s" if ev["duration_mean"] else ""
    return f"{100 * ev['success_rate']:.1f}% ({100 * lo:.0f}-{100 * hi:.0f}%){dur}, fouls {ev['fouls_mean']:.2f}"


def fcp_table() -> str:
    """FC Portugal's get-ups on both engines (evaluate_fcp.sh; SIM=mujoco writes fcp_mujoco/)."""
    server = _json(SERVER) or {}
    lines = ["| type | file | server (rcssserver3d 0.7.3) | sim=pybullet: success (95% CI), time, fouls/trial | sim=mujoco |",
             "|---|---|---|---|---|"]
    for t in range(5):
        for name, key in (("Get_Up_Back", "getup_back"), ("Get_Up_Front", "getup_front")):
            srv = server.get(f"r{t}", {}).get(key, {}).get("success")
            srv_text = "-" if srv is None else ("stands" if srv else "falls")
            cells = [_cell(_json(HERE / folder / f"r{t}_{name}" / "evaluation.json")) for folder in ("fcp", "fcp_mujoco")]
            lines.append(f"| r{t} | {name} | {srv_text} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


# MuJoCo runs: (run directory, what it is)
MUJOCO_RUNS = (("run_mujoco_back_scratch", "back, from scratch (experiment=getup_mujoco), stopped"),
               ("run_mujoco_back", "back, from the pybullet get-up (experiment=getup_mujoco_seeded)"),
               ("run_mujoco_back_margin", "back, stage two (experiment=getup_mujoco_margin)"),
               ("run_mujoco_front", "front, from scratch (experiment=getup_mujoco task.fall=front)"),
               ("run_mujoco_front_margin", "front, stage two (experiment=getup_mujoco_margin task.fall=front)"))
# 1,000-trial evaluations: (folder, behaviour, engine it was made on, engine judging it)
TRANSFER = (("evaluation_mujoco_back_1000", "run_mujoco_back_margin/result.xml", "mujoco", "mujoco"),
            ("evaluation_mujoco_front_1000", "run_mujoco_front_margin/result.xml", "mujoco", "mujoco"),
            ("evaluation_best_getup_a_1000", "best_getup_a.xml", "pybullet", "pybullet"),
            ("evaluation_best_getup_a_on_mujoco_1000", "best_getup_a.xml", "pybullet", "mujoco"),
            ("evaluation_mujoco_back_on_pybullet_1000", "run_mujoco_back_margin/result.xml", "mujoco", "pybullet"),
            ("evaluation_mujoco_front_on_pybullet_1000", "run_mujoco_front_margin/result.xml", "mujoco", "pybullet"))


def mujoco_table() -> str:
    lines = ["| run | success (summary, 95% CI) | time | 1st success gen (wall) | best gen | gens | fouls/trial | wall time |",
             "|---|---|---|---|---|---|---|---|"]
    for folder, label in MUJOCO_RUNS:
        run = HERE / folder
        if not (run / "generations.csv").exists():
            continue
        with (run / "generations.csv").open() as fh:
            rows = list(csv.DictReader(fh))
        first = next((r for r in rows if float(r["success_rate"]) > 0), None)
        first_text = f"{first['generation']} ({float(first['wall_time']):.0f} s)" if first else "none"
        s = _json(run / "summary.json")
        if s is None:  # stopped before its summary
            lines.append(f"| {label} | - | - | {first_text} | - | {rows[-1]['generation']} | - | {float(rows[-1]['wall_time']) / 60:.0f} min |")
            continue
        lo, hi = s["success_ci95"]
        dur = f"{s['duration_mean']:.3f} s" if s["duration_mean"] else "-"
        lines.append(f"| {label} | {100 * s['success_rate']:.1f}% ({100 * lo:.1f}-{100 * hi:.1f}%) of {s['trials']} | {dur} | "
                     f"{first_text} | {s['best_generation']} | {s['total_generations']} | {_fouls(s)} | {s['wall_time'] / 60:.0f} min |")
    lines += ["", "| behaviour | made on | judged on | success over 1,000 noisy trials (95% CI) | time | fouls/trial |",
              "|---|---|---|---|---|---|"]
    for folder, behaviour, made, judged in TRANSFER:
        ev = _json(HERE / folder / "evaluation.json")
        if ev is None:
            continue
        lo, hi = ev["success_ci95"]
        dur = f"{ev['duration_mean']:.3f} s" if ev["duration_mean"] else "-"
        lines.append(f"| {behaviour} | {made} | {judged} | {100 * ev['success_rate']:.1f}% ({100 * lo:.1f}-{100 * hi:.1f}%) "
                     f"| {dur} | {_fouls(ev)} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(table_5_1())
    print()
    print(fcp_table())
    print()
    print(mujoco_table())
