"""Artefacts replay as they were made: what a behaviour file records, and what a resumed run restores.

A behaviour file written by nao-lab carries, as attributes of its root element, the config keys
that decide how its episode is played (``behaviour.profile``, ``robot.type_id``, ``task.name``,
``sim.engine``, the task's ``RECORDED`` keys: a kick's stance and after move, a get-up's fall,
after pose and after move, and the engine's: its fitted ball-robot contact). ``mode=evaluate`` plays the file with them unless the command line
sets a key itself (then the command line wins, and a differing value is logged). ``task.name``,
``robot.type_id`` and ``sim.engine`` are the file's identity. A file is played as the task it was
made for or refused in one line (a get-up's slots judged as a kick measure nothing); a robot
type or engine other than the file's is one line saying how to ask for it, and played where the
command line asks (``sim=pybullet`` plays a MuJoCo-made file on pybullet: a transfer check). Files without them (FC Portugal's, older ones) play with the config.

A resumed run (``resume=<dir>``) runs the config stored in its checkpoint. The command line may
change only the budget (``BUDGET_KEYS``: a run that stopped on its budget goes on with a larger
one) and how the run is watched (``WATCH_GROUPS``: ``recorder=rerun``); any other key it sets to a value other than the run's is refused in one line naming the key.
"""

from __future__ import annotations

import copy
import logging
from pathlib import Path

from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from nao_lab.config import SCHEMAS, from_attribute, settings, task_schema, to_attribute, typed
from nao_lab.errors import NaoLabError
from nao_lab.plain_files import read_bounded

log = logging.getLogger("nao_lab")
IDENTITY = {"task.name": "task", "robot.type_id": "robot", "robot.model": "robot", "sim.engine": "sim"}  # key -> the group that chooses it
BUDGET_KEYS = ("optimiser.max_generations", "optimiser.total_frames", "optimiser.max_wall_time", "optimiser.workers",
               "evaluate.workers")
WATCH_GROUPS = ("recorder",)  # watching a run changes nothing of it: a resume may record, or stop recording


def command_line() -> list[str]:
    """The overrides this process was started with (none outside a Hydra run)."""
    try:
        return list(HydraConfig.get().overrides.task)
    except ValueError:  # HydraConfig is not set: a test calling run_experiment directly
        return []


def override_keys(overrides: list[str]) -> set[str]:
    """``+task.x=1`` -> ``task.x``; a group choice ``task=kick`` -> ``task``."""
    keys = set()
    for item in overrides:
        key = item.split("=", 1)[0].lstrip("+~")
        keys.add(key.split("@")[0])
    return keys


def _set_by(key: str, keys: set[str], groups: bool = True) -> bool:
    """Does the command line set ``key``: itself, a node above it, or (``groups``) the choice of
    its group (``task=kick`` sets every ``task.*``)?"""
    parts = key.split(".")
    return any(".".join(parts[:n]) in keys for n in range(1 if groups else 2, len(parts) + 1))


# -- behaviour files ------------------------------------------------------------------------
def recorded_settings(cfg: DictConfig) -> dict[str, str]:
    """What a behaviour file written by this run records of how it is played."""
    task = settings(cfg.task)
    robot = "robot.model" if "model" in cfg.robot else "robot.type_id"  # a league 2026 robot's, a NAO's
    out = {robot: to_attribute(cfg.robot[robot.split(".")[1]]), "task.name": to_attribute(task.name),
           "sim.engine": to_attribute(cfg.sim.engine)}
    out.update({f"task.{k}": to_attribute(getattr(task, k)) for k in type(task).RECORDED})
    sim = settings(cfg.sim)  # the engine's fitted contacts (a ball's bounce off the robot), where it has them
    out.update({f"sim.{k}": to_attribute(getattr(sim, k)) for k in getattr(type(sim), "RECORDED", ())})
    return out


def apply_recorded(cfg: DictConfig, recorded: dict[str, str], where: str, overrides: list[str]) -> DictConfig:
    """``cfg`` with the file's recorded settings, except where the command line sets them."""
    if not recorded:
        return cfg
    keys = override_keys(overrides)
    if "task.name" in recorded and task_schema(recorded["task.name"]) is not task_schema(to_attribute(cfg.task.name)):
        # a get-up's slots played as a kick (or the other way) judge nothing; a kick is a targeted kick's start
        raise NaoLabError(f"{where} was made for task.name={recorded['task.name']} (this run has "
                          f"{to_attribute(cfg.task.name)}): add task={recorded['task.name']} to play it")
    mine = "robot.model" if "model" in cfg.robot else "robot.type_id"
    for theirs in {"robot.model", "robot.type_id"} - {mine}:  # a NAO's file on a T1, or a T1's on a NAO
        if theirs in recorded:
            hint = f"robot=nao{recorded[theirs]}" if theirs.endswith("type_id") else f"robot={recorded[theirs].lower()}"
            raise NaoLabError(f"{where} was made for {theirs}={recorded[theirs]} (this run has {mine}="
                              f"{to_attribute(OmegaConf.select(cfg, mine))}): add {hint} to play it")
    cfg = copy.deepcopy(cfg)
    if "sim.engine" in recorded:  # a file older than its engine's newer settings was made with their old values;
        engine = recorded["sim.engine"]  # the engine first: it decides whether the rest apply
        old = made_before({"engine": from_attribute(engine)})
        recorded = {"sim.engine": engine, **{f"sim.{k}": to_attribute(v) for k, v in old.items() if k != "engine"},
                    **recorded}
    other_engine = False  # played on another engine than its own: the file's engine settings are not this one's
    for key, text in recorded.items():
        value = from_attribute(text)
        if other_engine and key.startswith("sim."):
            continue
        if OmegaConf.select(cfg, key, default="<absent>") == "<absent>":
            group = key.split(".")[0]
            if group in ("task", "sim") and group in cfg:  # another task's or engine's setting, not an unknown one
                log.info("%s records %s=%s, which %s=%s does not have: ignored", where, key, text,
                         "task" if group == "task" else "sim", to_attribute(cfg[group].get("name", cfg[group].get("engine"))))
            else:
                log.info("%s records %s=%s, which this version does not know: ignored", where, key, text)
            continue
        current = OmegaConf.select(cfg, key)
        same = to_attribute(current) == to_attribute(value)
        if key in IDENTITY:
            if same:
                continue
            if _set_by(key, keys):
                log.warning("%s was made with %s=%s; played with %s, as the command line says", where, key, text, current)
                other_engine = other_engine or key == "sim.engine"
                continue
            group = IDENTITY[key]
            # the robots' and engines' presets are named so (robot=nao3, robot=t1, sim=mujoco)
            hint = f"{group}={value}" if group != "robot" else (f"robot=nao{value}" if key.endswith("type_id")
                                                               else f"robot={str(value).lower()}")
            raise NaoLabError(f"{where} was made for {key}={text} (this run has {to_attribute(current)}): "
                              f"add {hint}, or name {group}= on the command line to play it here anyway")
        if _set_by(key, keys, groups=False):  # a group's choice (task=kick) leaves the file's keys
            if not same:
                log.warning("%s was made with %s=%s; played with %s, as the command line says", where, key, text,
                            to_attribute(current))
            continue
        if not same:
            log.info("played as the file records: %s=%s", key, text)
        try:
            OmegaConf.update(cfg, key, value, merge=False)
        except OmegaConfBaseException as err:
            raise NaoLabError(f"{where}: recorded {key}={text} is not valid here ({str(err).splitlines()[0]})") from None
    return cfg


def made_before(sim: dict) -> dict:
    """A stored ``sim`` group (a run's or a policy's config) completed with the values its engine's
    newer settings had before they were settings (``BEFORE``: MuJoCo's ball-robot contact was the
    server's mix), so an artefact made then replays as made, not with today's defaults."""
    cls = SCHEMAS.get(f"sim/{sim.get('engine')}")
    for key, value in getattr(cls, "BEFORE", {}).items():
        sim.setdefault(key, value)
    return sim


# -- resumed runs ---------------------------------------------------------------------------
def _leaves(node, prefix: str = "") -> dict[str, object]:
    out: dict[str, object] = {}
    if isinstance(node, dict):
        for k, v in node.items():
            out.update(_leaves(v, f"{prefix}{k}."))
    else:
        out[prefix[:-1]] = node
    return out


def check_own_run(run_dir, stored_yaml: str, what: str) -> None:
    """The checkpoint (``what``) is this directory's run: its config agrees with the one Hydra wrote
    when the directory's run began (``.hydra/config.yaml``; a resume writes its own beside it),
    budget and recorder aside. A checkpoint copied in from another run is refused in one line."""
    path = Path(run_dir) / ".hydra" / "config.yaml"
    if not path.exists():  # a run not started by the command line (a test's, a script's): nothing to hold it to
        return
    try:
        first = OmegaConf.to_container(OmegaConf.create(read_bounded(path, f"resume={run_dir}").decode()), resolve=True)
    except (OmegaConfBaseException, UnicodeDecodeError, ValueError) as err:
        raise NaoLabError(f"resume={run_dir}: {path} is not a config ({str(err).splitlines()[0]})") from None
    theirs = OmegaConf.to_container(OmegaConf.create(stored_yaml or "{}"), resolve=True, enum_to_str=True)
    if not isinstance(first, dict) or not isinstance(theirs, dict):
        raise NaoLabError(f"resume={run_dir}: {path} or {what}'s config is not a mapping")
    a, b = _leaves(first), _leaves(theirs)
    ignored = {"resume", "mode", "hydra", *BUDGET_KEYS, *WATCH_GROUPS}
    differ = sorted(k for k in set(a) & set(b)  # keys one version knows and the other not: not a difference
                    if to_attribute(a[k]) != to_attribute(b[k]) and k not in ignored and k.split(".")[0] not in ignored)
    if differ:
        k = "task.name" if "task.name" in differ else differ[0]
        raise NaoLabError(f"resume={run_dir}: {what} is not this directory's run: it has {k}={to_attribute(b[k])}, "
                          f"the run begun here {to_attribute(a[k])} ({path}); {len(differ)} key(s) differ")


def restore_run_config(cfg: DictConfig, stored_yaml: str, run_dir: str, overrides: list[str]) -> DictConfig:
    """The run's stored config, with the budget the command line gives; one line for any other
    key the command line sets to another value than the run's."""
    if not stored_yaml:
        raise NaoLabError(f"resume={run_dir}: the checkpoint holds no config (written by an older nao-lab)")
    stored = OmegaConf.create(stored_yaml)
    mine = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    theirs = OmegaConf.to_container(stored, resolve=True, enum_to_str=True)
    if isinstance(theirs.get("sim"), dict):
        made_before(theirs["sim"])
    own = f"optimiser={(theirs.get('optimiser') or {}).get('name')}"  # naming the run's own optimiser changes nothing
    keys = override_keys([o for o in overrides if o != own])
    ignored = {"resume", "mode", "hydra", *BUDGET_KEYS, *WATCH_GROUPS}
    a, b = _leaves(mine), _leaves(theirs)
    differ = sorted(k for k in set(a) | set(b)
                    if a.get(k) != b.get(k) and k not in ignored and k.split(".")[0] not in ignored)
    for key in differ:
        # refused if this command line asked for it (the key, its group, or an experiment, which
        # sets keys without naming them)
        if _set_by(key, keys) or "experiment" in keys:
            raise NaoLabError(f"resume={run_dir}: {key}={a.get(key)} differs from the run's {b.get(key)}; a resumed "
                              f"run keeps its config (only {', '.join(BUDGET_KEYS)} may change)")
    for group in WATCH_GROUPS:  # how the run is watched is this command line's, if it says
        if any(k == group or k.startswith(group + ".") for k in keys):
            theirs[group] = mine[group]
    restored = typed({**theirs, "resume": cfg.resume, "mode": mine["mode"]})
    for key in BUDGET_KEYS:  # the run's budget, unless this command line gives another
        if _set_by(key, keys):
            OmegaConf.update(restored, key, OmegaConf.select(cfg, key), merge=False)
    for key in differ:
        log.info("resume: %s=%s as the run has it (this command line's default: %s)", key, b.get(key), a.get(key))
    return restored
