"""``mode=summarise``: a multirun directory's jobs as one table and one plot.

Each job directory (Hydra's ``<sweep dir>/<n>/``) holds its overrides (``.hydra/overrides.yaml``)
and its records (a run's ``summary.json`` and ``generations.csv``, an evaluation's
``evaluation.json``). The keys whose values differ between jobs are the swept keys; a setting is
one combination of the swept keys other than the seeds (``summarise.seed_keys``), and its row
gives each figure's mean +- sd over its seeds. Written into the multirun directory:
``summary.md`` (Markdown), ``summary.csv`` and ``grid_fitness.png`` (best fitness against
generation, one line per setting with a band over its seeds). A job that has no record yet (still
running, crashed) is listed as missing, never averaged in. A ``-m`` grid is summarised when its
last job ends (``SummariseAtEnd``, a Hydra callback in ``conf/config.yaml``); ``mode=summarise``
summarises one again, while it runs or after more jobs were added.

The grouping is ours, not pandas': a dict of settings and a mean and sd over seeds are a few lines,
pandas a 12.8 MB wheel with three more dependencies (pytz, python-dateutil, tzdata).
"""

from __future__ import annotations

import csv
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np
import yaml  # OmegaConf's parser: its errors are PyYAML's
from hydra.experimental.callback import Callback
from hydra.utils import to_absolute_path
from omegaconf import DictConfig, ListConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException
from tabulate import tabulate

from nao_lab.errors import NaoLabError
from nao_lab.plain_files import read_json
from nao_lab.plots import plot_grid, read_generations
from nao_lab.tasks import TASKS
from nao_lab.settings import CONF, defaults_from

log = logging.getLogger("nao_lab")

# (column, the record's key, scale, format) of a run's own figures, after its task's
RUN_FIGURES = [
    ("first success gen", "first_success_generation", 1.0, "{:.1f}"),
    ("fouls / trial", "fouls_mean", 1.0, "{:.3f}"),
    ("result fitness", "result_fitness_mean", 1.0, "{:.3f}"),
    ("generations", "total_generations", 1.0, "{:.0f}"),
    ("wall time (s)", "wall_time", 1.0, "{:.0f}"),
]


def figures() -> list[tuple[str, str, float, str]]:
    """The columns a row may report (each when any job has it): every task's table, then the run's."""
    seen: dict[str, tuple[str, str, float, str]] = {}
    for k in TASKS.values():
        for f in k.table:
            seen.setdefault(f.key, (f.label, f.key, f.scale, f.fmt))
    return list(seen.values()) + RUN_FIGURES


@dataclass
@defaults_from("config", "summarise")
class SummariseSettings:
    """mode=summarise (``conf/config.yaml`` documents each)."""

    dir: Optional[str] = CONF
    seed_keys: list[str] = field(default_factory=lambda: ["optimiser.seed", "evaluate.seed"])


@dataclass
class Job:
    path: Path
    overrides: dict[str, str]
    record: dict | None
    generations: dict[str, np.ndarray] = field(default_factory=dict)


def _is_job(d: Path) -> bool:
    """A job of the grid: its overrides, and Hydra's record that a multirun made it (not, say, the
    run directory of a summarise kept beside the jobs)."""
    if not (d / ".hydra" / "overrides.yaml").is_file():
        return False
    try:
        return str(OmegaConf.load(d / ".hydra" / "hydra.yaml").hydra.mode) == "MULTIRUN"
    except Exception:  # no hydra.yaml (or an older Hydra's): the overrides decide
        return True


def read_jobs(sweep: Path) -> list[Job]:
    jobs = []
    for d in sorted((p for p in sweep.iterdir() if _is_job(p)),
                    key=lambda p: (not p.name.isdigit(), int(p.name) if p.name.isdigit() else 0, p.name)):
        where = d / ".hydra" / "overrides.yaml"
        try:
            loaded = OmegaConf.load(where)
        except (OmegaConfBaseException, yaml.YAMLError, ValueError, TypeError) as err:  # not YAML
            raise NaoLabError(f"{where}: not a list of overrides ({str(err).splitlines()[0]})") from None
        if loaded is not None and not isinstance(loaded, ListConfig):  # Hydra writes a list: key=value strings
            raise NaoLabError(f"{where}: not a list of overrides (a {type(loaded).__name__.removesuffix('Config').lower()})")
        items = list(loaded or [])
        if not all(isinstance(o, str) for o in items):
            raise NaoLabError(f"{where}: not a list of overrides (an entry is not a key=value string)")
        overrides = dict(o.lstrip("+~").split("=", 1) for o in items if "=" in o)
        record = None
        for name in ("summary.json", "evaluation.json"):
            if (d / name).is_file():
                try:
                    record = read_json(d / name, "mode=summarise")
                except NaoLabError as err:
                    log.warning("%s; the job is counted as missing", err)
                if record is not None and not isinstance(record, dict):
                    log.warning("%s: not a record (a JSON %s); the job is counted as missing", d / name,
                                type(record).__name__)
                    record = None
                break
        gens = read_generations(d / "generations.csv") if (d / "generations.csv").is_file() else {}
        jobs.append(Job(d, overrides, record, gens))
    return jobs


def swept_keys(jobs: list[Job]) -> list[str]:
    keys = sorted({k for j in jobs for k in j.overrides})
    return [k for k in keys if len({j.overrides.get(k) for j in jobs}) > 1]


def _stats(values: list[float]) -> tuple[float, float, int]:
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return math.nan, math.nan, 0
    return float(np.mean(v)), float(np.std(v, ddof=1)) if len(v) > 1 else 0.0, len(v)


def summarise_grid(s: SummariseSettings) -> dict:
    """Writes summary.md, summary.csv and grid_fitness.png into ``s.dir``; returns the table."""
    if not s.dir:
        raise NaoLabError("mode=summarise needs summarise.dir=<a multirun directory> (e.g. multirun/<date>/<time>)")
    sweep = Path(to_absolute_path(s.dir))
    if not sweep.is_dir():
        raise NaoLabError(f"summarise.dir={s.dir}: no such directory")
    jobs = read_jobs(sweep)
    if not jobs:
        raise NaoLabError(f"summarise.dir={s.dir}: no job directories (<n>/.hydra/overrides.yaml) in it")
    keys = swept_keys(jobs)
    setting_keys = [k for k in keys if k not in s.seed_keys]
    groups: dict[tuple, list[Job]] = {}
    for j in jobs:
        groups.setdefault(tuple(j.overrides.get(k, "") for k in setting_keys), []).append(j)
    present = [f for f in figures() if any(j.record and j.record.get(f[1]) is not None for j in jobs)]
    rows = []
    for setting, members in groups.items():
        done = [j for j in members if j.record is not None]
        row = {k: v for k, v in zip(setting_keys, setting)}
        row.update(jobs=len(members), finished=len(done))
        for col, key, scale, _ in present:
            mean, sd, n = _stats([scale * j.record[key] if j.record.get(key) is not None else None for j in done])
            row[col], row[f"{col} sd"], row[f"{col} n"] = mean, sd, n
        row["missing"] = ", ".join(j.path.name for j in members if j.record is None)
        rows.append(row)
    _write_csv(sweep / "summary.csv", rows)
    (sweep / "summary.md").write_text(_markdown(sweep, rows, setting_keys, present, keys, s.seed_keys))
    curves = {(", ".join(f"{k}={v}" for k, v in zip(setting_keys, setting)) or "all"): [j.generations for j in members
                                                                                      if j.generations]
              for setting, members in groups.items()}
    curves = {k: v for k, v in curves.items() if v}
    if curves:
        plot_grid(sweep / "grid_fitness.png", curves)
    log.info("%d jobs, %d settings (swept: %s); wrote %s, %s%s", len(jobs), len(rows), ", ".join(keys) or "nothing",
             sweep / "summary.md", sweep / "summary.csv", f", {sweep / 'grid_fitness.png'}" if curves else "")
    return {"settings": rows, "swept": keys}


def _write_csv(path: Path, rows: list[dict]) -> None:
    cols = list(dict.fromkeys(k for r in rows for k in r))
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, cols)
        w.writeheader()
        w.writerows(rows)


def _markdown(sweep: Path, rows: list[dict], setting_keys: list[str], present, keys, seed_keys) -> str:
    seeds = [k for k in keys if k in seed_keys]
    head = [f"# Grid summary: {sweep.name}", "",
            f"Swept: {', '.join(keys) or 'nothing'}; mean +- sd over {', '.join(seeds) or 'one job per setting'}.", ""]
    cols = setting_keys + ["jobs"] + [c for c, *_ in present]
    cells = []
    for r in rows:
        row = [str(r[k]) for k in setting_keys] + [f"{r['finished']}/{r['jobs']}"]
        for col, _, _, fmt in present:
            m, sd, n = r[col], r[f"{col} sd"], r[f"{col} n"]
            row.append("-" if n == 0 else fmt.format(m) + (f" +- {fmt.format(sd)}" if n > 1 else ""))
        cells.append(row)
    lines = [tabulate(cells, cols, tablefmt="github", disable_numparse=True)]  # the cells are formatted already
    missing = [f"- {', '.join(f'{k}={v}' for k, v in r.items() if k in setting_keys)}: jobs {r['missing']} have no record"
               for r in rows if r["missing"]]
    return "\n".join(head + lines + ([""] + missing if missing else [])) + "\n"


class SummariseAtEnd(Callback):
    """Hydra's callback at a multirun's end: the grid's summary in its sweep directory, as
    ``mode=summarise`` writes it (a grid that cannot be summarised is a warning: its jobs stand)."""

    def on_multirun_end(self, config: DictConfig, **kwargs) -> None:
        if config.get("mode") == "summarise":  # a grid of summaries is not a grid of runs
            return
        s = SummariseSettings(dir=str(config.hydra.sweep.dir), seed_keys=list(config.summarise.seed_keys))
        try:
            summarise_grid(s)
        except NaoLabError as err:
            log.warning("the grid's summary: %s", err)
