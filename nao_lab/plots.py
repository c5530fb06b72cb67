"""A run directory's pictures (matplotlib, Agg: no display needed): the search's fitness and
success rate per generation, a PPO run's learning curves, and a grid's curves per setting (an
evaluation's distribution is its task's: ``TaskKind.plot``).

Each function reads plain records (generations.csv rows, outcome records) and writes one PNG;
a failure to draw is logged and never costs the run its results.
"""

from __future__ import annotations

import csv
import logging
import math
from pathlib import Path

import numpy as np

log = logging.getLogger("nao_lab")


def pyplot():
    import matplotlib

    matplotlib.use("Agg")  # before pyplot: no display on a cluster node or in CI
    import matplotlib.pyplot as plt

    return plt


def read_generations(path: Path, key: str = "generation") -> dict[str, np.ndarray]:
    """generations.csv (or any CSV counted by ``key``: a PPO run's progress.csv by iteration) as
    columns of floats (a row cut short by an interruption is skipped)."""
    if not Path(path).exists():
        return {}
    with Path(path).open() as fh:
        rows = [r for r in csv.DictReader(fh) if None not in r.values() and (r.get(key) or "").isdigit()]
    keys = rows[0].keys() if rows else ()
    return {k: np.array([float(r[k]) if r[k] not in ("", "nan") else math.nan for r in rows]) for k in keys}


def plot_fitness(run_dir: Path, title: str = "") -> Path | None:
    """``fitness.png``: best, mean and median fitness per generation; success rate on the right axis."""
    run_dir = Path(run_dir)
    g = read_generations(run_dir / "generations.csv")
    if not g or not len(g.get("generation", ())):
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    x = g["generation"]
    for key, style, colour in (("best", "-", "tab:blue"), ("mean", "--", "tab:orange"), ("median", ":", "tab:purple")):
        ax.plot(x, g[key], style, color=colour, label=f"{key} candidate" if key == "best" else f"{key} of the population")
    from matplotlib.ticker import MaxNLocator

    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (mean over a candidate's trials)")
    right = ax.twinx()
    right.plot(x, 100 * g["success_rate"], color="tab:green", alpha=0.6, label="success rate")
    right.set_ylabel("successful trials (%)", color="tab:green")
    right.set_ylim(-2, 102)
    lines = ax.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    ax.legend(lines, [ln.get_label() for ln in lines], loc="lower right", fontsize=8)
    ax.set_title(title or run_dir.name, fontsize=10)
    ax.grid(alpha=0.3)
    return save(fig, run_dir / "fitness.png")


def _smooth(x: np.ndarray, y: np.ndarray, n: int = 20) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) where y is finite (an iteration with no finished episode has none), and y's running
    mean over the last ``n`` such points."""
    ok = np.isfinite(y)
    x, y = x[ok], y[ok]
    if not len(y):
        return x, y
    c = np.cumsum(np.insert(y, 0, 0.0))
    k = np.arange(1, len(y) + 1)
    lo = np.maximum(0, k - n)
    return x, (c[k] - c[lo]) / (k - lo)


def plot_learning(out: Path, progress: Path, evaluation: Path, skill: str = "", success_first: bool = True,
                  score_label: str = "score") -> Path | None:
    """``learning.png`` of a PPO run: the training episodes' mean return, and their success rate
    (or, for a task whose successes come late (``success_first`` false), its score until one comes), per frame (each iteration's, faint, and a running mean over 20 iterations), with
    the deterministic evaluations' fitness and success rate (or score) on top."""
    p, e = read_generations(progress, "iteration"), read_generations(evaluation, "iteration")
    if not p or not len(p.get("frames", ())):
        return None
    plt = pyplot()
    fig, (ax, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    x = p["frames"] / 1e6
    rx, ry = _smooth(x, p["return_mean"], 1)
    ax.plot(rx, ry, color="tab:blue", alpha=0.25)
    ax.plot(*_smooth(x, p["return_mean"]), color="tab:blue", label="training episodes' return (running mean)")
    ax.set_xlabel("frames (millions)")
    ax.set_ylabel("mean episode return (the training reward)", color="tab:blue")
    ax.grid(alpha=0.3)
    evaluated = bool(e) and len(e.get("frames", ())) > 0
    if evaluated:
        twin = ax.twinx()
        twin.plot(e["frames"] / 1e6, e["return_mean"], "o-", color="tab:red", ms=3, label="evaluation: fitness")
        twin.set_ylabel("evaluation fitness (the slot episode's)", color="tab:red")
        lines = ax.get_legend_handles_labels()[0] + twin.get_legend_handles_labels()[0]
        ax.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="lower right")
    else:
        ax.legend(fontsize=8)
    has_success = np.nanmax(np.nan_to_num(p["success_rate"], nan=0.0)) > 0 or success_first
    key, label = ("success_rate", "success rate (%)") if has_success else ("score_mean", score_label)
    scale = 100.0 if key == "success_rate" else 1.0
    sx, sy = _smooth(x, scale * p[key], 1)
    right.plot(sx, sy, color="tab:green", alpha=0.25)
    right.plot(*_smooth(x, scale * p[key]), color="tab:green", label="training episodes (running mean)")
    if evaluated:
        right.plot(e["frames"] / 1e6, scale * e[key], "o-", color="tab:red", ms=3, label="evaluation")
    right.set_xlabel("frames (millions)")
    right.set_ylabel(label)
    right.grid(alpha=0.3)
    right.legend(fontsize=8)
    fig.suptitle(f"PPO {skill}", fontsize=10)
    return save(fig, Path(out))


def plot_grid(out: Path, curves: dict[str, list[dict[str, np.ndarray]]], key: str = "best") -> Path | None:
    """One line per setting (the mean over its seeds) with a band of +- one sd, ``key`` against generation."""
    if not curves:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, runs in curves.items():
        runs = [r for r in runs if len(r.get("generation", ()))]
        if not runs:
            continue
        n = min(len(r["generation"]) for r in runs)  # the generations every seed reached
        y = np.array([r[key][:n] for r in runs])
        x = runs[0]["generation"][:n]
        mean, sd = y.mean(0), y.std(0)
        ax.plot(x, mean, label=f"{label} ({len(runs)} seed{'s' if len(runs) > 1 else ''})")
        if len(runs) > 1:
            ax.fill_between(x, mean - sd, mean + sd, alpha=0.2)
    ax.set_xlabel("generation")
    ax.set_ylabel(f"{key} fitness")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save(fig, Path(out))


def save(fig, path: Path) -> Path | None:
    plt = pyplot()
    try:
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        return path
    except Exception as err:  # a picture is never worth the run's results
        log.warning("%s: could not be drawn (%s)", path, err)
        return None
    finally:
        plt.close(fig)
