"""The typed config: the runtime settings dataclasses, stored in Hydra's ConfigStore.

Each group's schema *is* the settings class the code runs on (``PybulletSettings``,
``ServerSettings``, ``RefereeSettings``, ``GetUpSettings``, ``KickSettings``, the reward
settings, ``BehaviourSettings``, ``NeuralBehaviourSettings``, ``CmaSettings``, ``PpoSettings``), defined once in its own module. The YAML
files in ``conf/`` extend them (``defaults: [/schema/<group>/<name>@_here_]``) and comment
every key; a misspelt key, a wrong type or an unknown choice (an Enum) fails at compose
time, naming the key. ``settings(cfg.<group>)`` turns a composed node into its dataclass
(whose ``__post_init__`` checks ranges); code past that never sees a DictConfig. A class's
defaults are read from the YAML of the group's default option (``nao_lab.settings.defaults_from``):
each value is written once, in ``conf/``, with its comment.
"""

from __future__ import annotations

import importlib
import json
from dataclasses import dataclass, field, fields
from enum import Enum, StrEnum
from typing import Any, Optional, get_type_hints

from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from nao_lab.behaviours.neural import NeuralBehaviourSettings
from nao_lab.behaviours.settings import BehaviourSettings, GaitBehaviourSettings
from nao_lab.errors import NaoLabError
from nao_lab.paths import CONF_DIR
from nao_lab.optimisers.cma_es import CmaSettings
from nao_lab.optimisers.ppo_settings import PpoSettings
from nao_lab.recorders.rerun import NoRecorderSettings, RerunSettings
from nao_lab.robot.league_robots import LeagueRobotSettings
from nao_lab.robot.model import RobotSettings
from nao_lab.settings import CONF, at_least, check_bounds, coerce_fields, defaults_from, within
from nao_lab.summarise import SummariseSettings
from nao_lab.sim.poses import StartPoseName
from nao_lab.sim.engines import settings_class
from nao_lab.sim.league_settings import LeagueWorldSettings
from nao_lab.sim.mujoco_backend import MujocoSettings
from nao_lab.sim.pybullet_backend import PybulletSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.ensemble import EnsembleSettings
from nao_lab.sim.simspark_sim import SimsparkSettings
from nao_lab.sim.simulator import ServerSettings, physics_noise
from nao_lab.tasks import TASKS, kind


# the schema of each group option's file: /schema/<key> (the tasks' and rewards' from the task
# registry: ``schemas()``)
SCHEMAS: dict[str, type] = {
    "robot": RobotSettings,
    "robot_league": LeagueRobotSettings,
    "sim/pybullet": PybulletSettings,
    "sim/mujoco": MujocoSettings,
    "sim/league": LeagueWorldSettings,
    "sim/simspark": SimsparkSettings,
    "sim/ensemble": EnsembleSettings,
    "server": ServerSettings,
    "referee": RefereeSettings,
    "behaviour": BehaviourSettings,
    "behaviour/neural": NeuralBehaviourSettings,
    "behaviour/gait": GaitBehaviourSettings,
    "optimiser/cma": CmaSettings,
    "optimiser/ppo": PpoSettings,
    "recorder/none": NoRecorderSettings,
    "recorder/rerun": RerunSettings,
}


def schemas() -> dict[str, type]:
    """Every group option's schema: ``SCHEMAS`` and each registered task's settings and reward, as
    its module names them (task/getup, reward/kick, ...)."""
    out = dict(SCHEMAS)
    for k in TASKS.values():
        out[f"task/{k.settings.__module__.rpartition('.')[2]}"] = k.settings
        out[f"reward/{k.reward.__module__.rpartition('.')[2]}"] = k.reward
    return out


class Mode(StrEnum):
    run = "run"  # optimise (task + optimiser)
    evaluate = "evaluate"  # play behaviour.file in noisy trials
    check = "check"  # robot summary + a passive episode
    demo = "demo"  # wave the arms
    replay = "replay"  # play behaviour.file once (or replay.episodes times) and record it
    summarise = "summarise"  # a multirun directory's jobs as one table and plot


@dataclass
@defaults_from("config", "evaluate", also=("noise/evaluation",))
class EvaluateSettings:
    """mode=evaluate and the fresh trials of a run's summary (``conf/config.yaml`` documents each)."""

    trials: int = within(CONF, 1, 1_000_000)
    seed: int = within(CONF, 0, 2**32 - 1)
    workers: int = within(CONF, 0, 4096)
    beam_noise_xy: float = at_least(CONF)
    beam_noise_angle: float = at_least(CONF)
    noise_joint: float = at_least(CONF)
    noise_command: float = at_least(CONF)
    noise_mass: float = physics_noise("noise_mass")  # the world's noise (ServerSettings' PHYSICS_KEYS, their ranges)
    noise_torque: float = physics_noise("noise_torque")
    noise_friction: float = physics_noise("noise_friction")
    noise_softness: float = physics_noise("noise_softness")
    noise_delay: float = physics_noise("noise_delay")
    target_grid: tuple[int, int] = within(CONF, 1, 100)  # at most 100 x 100 targets

    def __post_init__(self) -> None:
        coerce_fields(self, "evaluate")


@dataclass
@defaults_from("config", "env")
class EnvSettings:
    """The environment of mode=check and mode=demo."""

    start_pose: StartPoseName = CONF
    ball: bool = CONF


@dataclass
@defaults_from("config", "demo")
class DemoSettings:
    seconds: float = within(CONF, 0.0, 600.0, open_lo=True)
    amplitude_deg: float = CONF
    frequency_hz: float = CONF


@dataclass
@defaults_from("config", "check")
class CheckSettings:
    cycles: int = within(CONF, 1, 1_000_000)


@dataclass
@defaults_from("config", "replay")
class ReplaySettings:
    """mode=replay (``conf/config.yaml`` documents each)."""

    episodes: int = within(CONF, 1, 10_000)
    noise: bool = CONF


@dataclass
@defaults_from("config")
class Config:
    """The root: one node per group, then the keys of ``conf/config.yaml``."""

    robot: Any = None  # RobotSettings (a NAO type) | LeagueRobotSettings (T1, K1), chosen by the robot's file
    sim: Any = None  # an engine's settings (conf/sim/*.yaml)
    server: ServerSettings = field(default_factory=ServerSettings)
    referee: RefereeSettings = field(default_factory=RefereeSettings)
    task: Any = None  # GetUpSettings | KickSettings, chosen by the task's file
    reward: Any = None  # GetUpRewardSettings | KickRewardSettings, chosen by the reward's file
    behaviour: Any = None  # BehaviourSettings (slots) | NeuralBehaviourSettings, chosen by the behaviour's file
    optimiser: Any = None  # an optimiser's settings (conf/optimiser/*.yaml)
    recorder: Any = None  # a recorder's settings (conf/recorder/*.yaml)
    evaluate: EvaluateSettings = field(default_factory=EvaluateSettings)
    env: EnvSettings = field(default_factory=EnvSettings)
    demo: DemoSettings = field(default_factory=DemoSettings)
    check: CheckSettings = field(default_factory=CheckSettings)
    replay: ReplaySettings = field(default_factory=ReplaySettings)
    summarise: SummariseSettings = field(default_factory=SummariseSettings)
    mode: Mode = CONF
    seed: int = within(CONF, 0, 2**32 - 1)
    resume: Optional[str] = CONF
    modules: list[str] = field(default_factory=list)  # further modules to import first (tasks of other packages)


def register() -> None:
    # ${nao_lab.title:back} -> Back: a file named after a setting (FC Portugal's Get_Up_Back.xml)
    OmegaConf.register_new_resolver("nao_lab.title", lambda text: str(text).title(), replace=True)
    cs = ConfigStore.instance()
    cs.store(name="nao_lab_schema", node=_schema(Config))
    # Group schemas live in their own group, so `--help` and error messages list only real choices.
    for key, cls in schemas().items():
        group, _, name = key.rpartition("/")
        cs.store(group=f"schema/{group}" if group else "schema", name=name or key, node=_schema(cls))


def _schema(cls: type) -> DictConfig:
    """``cls`` as a schema the YAML can set: a frozen dataclass (the runtime objects are
    immutable) would make OmegaConf's node read-only too."""
    node = OmegaConf.structured(cls)
    _writable(node)
    return node


def _writable(node) -> None:
    node._set_flag("readonly", None)  # None: inherited (from the root: writable)
    if isinstance(node, DictConfig):
        for key in node.keys():
            child = node._get_node(key)
            if isinstance(child, DictConfig):
                _writable(child)


def _answers_to(cls: type) -> set[str]:
    """The choices a group's settings class stands for: its ``name`` field's default, or every
    value of the Enum that types it (the get-up's rewards, the kicks)."""
    kind = get_type_hints(cls).get("name")
    if isinstance(kind, type) and issubclass(kind, Enum):
        return {m.value for m in kind}
    return {next(f.default for f in fields(cls) if f.name == "name")}


def _group_class(group: str, node: dict) -> type:
    """The schema of a group's node, told by the key that names its choice (``sim.engine``, the
    robot's ``model`` or ``type_id``, else ``name``)."""
    if group == "sim":
        return settings_class(node.get("engine"))
    if group == "robot":  # a NAO is a heterogeneous type, a league 2026 robot a model of the server's
        return LeagueRobotSettings if "model" in node else RobotSettings
    name = str(node.get("name"))
    classes = [cls for key, cls in schemas().items() if key.split("/")[0] == group]
    for cls in classes:
        if name in _answers_to(cls):
            return cls
    options = sorted(set().union(*(_answers_to(c) for c in classes)))
    raise NaoLabError(f"{group}.name={name!r} is not a choice of {group}: choose one of {', '.join(options)}")


def task_schema(name: str) -> type:
    """The settings class of ``task.name`` (the get-up's, or the kicks' shared one)."""
    try:
        return kind(name).settings
    except ValueError as err:
        raise NaoLabError(str(err)) from None


# keys that older versions wrote into a run's config and that no longer exist (a resumed old run)
REMOVED_KEYS = ("task.lying_height", "env.action_mode")


def _drop_removed(data: dict) -> None:
    for node in data.values():
        if isinstance(node, dict):
            node.pop("_target_", None)  # the groups were built by instantiate once

    for key in REMOVED_KEYS:
        group, _, name = key.partition(".")
        (data.get(group) or {}).pop(name, None)


def _import_modules(modules) -> None:
    """``modules``: further modules to import first (a task of another package registers itself)."""
    for module in modules or ():
        try:
            importlib.import_module(str(module))
        except ImportError as err:
            raise NaoLabError(f"modules: cannot import {module} ({err})") from None


def typed(cfg: DictConfig | dict) -> DictConfig:
    """Any full config (composed, or a run's stored ``.hydra/config.yaml``) as the typed schema,
    so that it is checked, and built into settings, the same way whatever it came from."""
    data = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True) if isinstance(cfg, DictConfig) else dict(cfg)
    data.pop("hydra", None)
    _drop_removed(data)
    _import_modules(data.get("modules"))
    base = _schema(Config)
    try:
        for group in ("robot", "sim", "task", "reward", "behaviour", "optimiser", "recorder"):
            base[group] = _schema(_group_class(group, data.get(group) or {}))
        return OmegaConf.merge(base, data)
    except OmegaConfBaseException as err:
        raise NaoLabError(str(err).splitlines()[0] + f" (key {getattr(err, 'full_key', '?')})") from None


def settings(node: DictConfig):
    """A composed group node -> its settings dataclass; a range a class refuses is one line."""
    try:
        obj = OmegaConf.to_object(node)
    except OmegaConfBaseException as err:  # a __post_init__'s ValueError, wrapped
        raise NaoLabError(str(err.__cause__ or err).splitlines()[0]) from None
    except ValueError as err:
        raise NaoLabError(str(err)) from None
    if isinstance(obj, dict):
        raise NaoLabError(f"{node._key()}: not a typed node (its file must extend a /schema/ entry)")
    try:  # finite numbers within their ranges, whichever class (nao_lab.settings)
        check_bounds(obj, str(node._key()))
    except ValueError as err:
        raise NaoLabError(str(err)) from None
    return obj


def preset(group: str, name: str):
    """The settings of ``conf/<group>/<name>.yaml`` without Hydra (``NaoEnv``, the bench,
    ``gymnasium.make``): its defaults list (schema, then files of the same group) and its keys."""
    node = _load_preset(group, name)
    try:
        return OmegaConf.to_object(node)
    except OmegaConfBaseException as err:
        raise ValueError(str(err.__cause__ or err).splitlines()[0]) from None


def _load_preset(group: str, name: str) -> DictConfig:
    path = CONF_DIR / group / f"{name}.yaml"
    if not path.is_file():
        options = ", ".join(sorted(p.stem for p in (CONF_DIR / group).glob("*.yaml")))
        raise ValueError(f"{group}={name!r} is not a preset: choose one of {options}")
    data = OmegaConf.load(path)
    base = None
    for entry in data.pop("defaults", []):
        if isinstance(entry, str) and entry.startswith("/schema/"):
            key = entry[len("/schema/"):].split("@")[0]
            cls = schemas()[key]
            base = _schema(cls) if base is None else OmegaConf.merge(base, _schema(cls))
        elif isinstance(entry, str) and entry != "_self_":
            nested = _load_preset(group, entry)
            base = nested if base is None else OmegaConf.merge(base, nested)
    return OmegaConf.merge(base, data) if base is not None else data


def to_attribute(value) -> str:
    """A setting as an XML attribute value (``from_attribute`` reads it back)."""
    if isinstance(value, StrEnum):
        return value.value
    if isinstance(value, (list, tuple)):
        return json.dumps(list(value))
    return str(value)


def from_attribute(text: str):
    try:
        return json.loads(text)
    except ValueError:
        return text
