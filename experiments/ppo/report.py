"""The PPO runs' table and curves: ``.venv/bin/python experiments/ppo/report.py``.

Reads each run directory's progress.csv and evaluation.csv (and summary.json where the run has
finished), prints a Markdown table for README.md and writes ``curves.png`` (mean training
return and success rate or score against frames, one line per run).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))
from nao_lab.plots import pyplot as _pyplot, _smooth, read_generations  # noqa: E402

# run directory -> what it is: the dissertation's setup (curves.png), then the attempts to make it learn (attempts.png)
RUNS = {
    "getup_height": "get-up, eq. 5.8 (height per step)",
    "getup_progress_delta": "get-up, eq. 5.10 (progress with its change, per step)",
    "getup_discounted": "get-up, eq. 5.7 (sparse, at the end)",
    "kick_sparse": "kick, eq. 6.4 (sparse)",
    "targeted_kick": "targeted kick, eq. 7.2 (sparse)",
}
ATTEMPTS = {
    "attempt_easy_starts": "get-up 5.8, stand pays to the timeout, 75% crouching / sitting starts",
    "attempt_delta": "as above, delta actions (7 deg a cycle), previous action observed, log std -1.5",
    "attempt_imitation": "get-up 5.8, stand pays to the timeout, cloned from the slot get-ups (clock, noisy world, 256x256)",
    "attempt_crouch": "get-up 5.8, stand pays to the timeout, delta actions, every start crouching",
    "attempt_half_crouch": "as above, every start half crouching",
    "attempt_half_crouch_no_freeze": "as above, fouls counted and penalised but not frozen (referee.penalty=record)",
    "attempt_half_crouch_progress": "half crouching, eq. 5.9 (progress), stand pays to the timeout, delta actions",
    "attempt_kick_shaped": "kick 6.4 with the foot-approach and ball-progress terms (1 a metre), delta actions",
    "attempt_upright_still": "get-up 5.8, stand pays to the timeout, upright (0.5) and joint-speed (0.01) terms, previous action observed",
    "attempt_curriculum": "curriculum stage 2: the no-freeze half crouch's networks, half the starts crouching / half crouching, half falls",
    "attempt_residual": "residual over the two slot get-ups (5 deg, log std -2.3), 5.8 with the stand paid, clock, noisy world",
}


def _last(col: np.ndarray, n: int = 20) -> float:
    v = col[np.isfinite(col)][-n:]
    return float(v.mean()) if len(v) else math.nan


def _fmt(v, pct: bool = False) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{100 * v:.1f}%" if pct else f"{v:.3g}"


def main() -> None:
    report(RUNS, "curves.png", "PPO (TorchRL), MuJoCo engine, Table 5.2's settings")
    print()
    report(ATTEMPTS, "attempts.png", "PPO (TorchRL), MuJoCo engine: the attempts to make it learn")


def report(runs: dict, png: str, title: str) -> None:
    rows, curves = [], {}
    for name, what in runs.items():
        d = HERE / name
        p = read_generations(d / "progress.csv", "iteration")
        if not p or not len(p.get("frames", ())):
            continue
        e = read_generations(d / "evaluation.csv", "iteration")
        summary = json.loads((d / "summary.json").read_text()) if (d / "summary.json").exists() else {}
        best = None
        if e and len(e.get("success_rate", ())):
            k = int(np.nanargmax(e["success_rate"] * 1e3 + np.nan_to_num(e["return_mean"], nan=-1e9)))
            best = (int(e["iteration"][k]), e["success_rate"][k], e["score_mean"][k], e["return_mean"][k])
        rows.append((what, int(p["frames"][-1]), p["wall_time"][-1] / 3600, _last(p["return_mean"]),
                     _last(p["length_mean"]), _last(p["success_rate"]), _last(p["score_mean"]), best, summary))
        curves[name] = p
    print("| run | frames | wall h | return (last 20 iterations) | episode length | success (training) | "
          "score (training) | best evaluation (iteration: success, score, fitness) | final (200 noisy trials) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for what, frames, wall, ret, length, succ, score, best, summary in rows:
        b = f"{best[0]}: {_fmt(best[1], True)}, {_fmt(best[2])}, {_fmt(best[3])}" if best else "-"
        final = "-"
        if summary.get("trials"):
            final = (f"{_fmt(summary.get('success_rate'), True)}" if "success_rate" in summary else
                     f"{_fmt(summary.get('distance_mean'))} m" + (f", error {_fmt(summary.get('error_mean'))} m"
                                                               if "error_mean" in summary else ""))
        print(f"| {what} | {frames:,} | {wall:.2f} | {_fmt(ret)} | {_fmt(length)} | {_fmt(succ, True)} | {_fmt(score)} "
              f"| {b} | {final} |")
    if curves:
        plt = _pyplot()
        fig, (ax, right) = plt.subplots(1, 2, figsize=(12, 4.5))
        for name, p in curves.items():
            x = p["frames"] / 1e6
            rx, ret = _smooth(x, p["return_mean"])  # a running mean over 20 iterations with episodes
            scale = np.nanmax(np.abs(ret)) or 1.0
            ax.plot(rx, ret / scale, label=f"{name} (/ {scale:.3g})", alpha=0.8)
            right.plot(*_smooth(x, 100 * p["success_rate"]), label=name, alpha=0.8)
        ax.set_xlabel("frames (millions)")
        ax.set_ylabel("mean training return, running mean (scaled to its largest)")
        right.set_xlabel("frames (millions)")
        right.set_ylabel("successful training episodes (%, running mean)")
        for a in (ax, right):
            a.grid(alpha=0.3)
            a.legend(fontsize=7)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        fig.savefig(HERE / png, dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main()
