"""The physics engines, keyed by ``sim.engine``: the one seam a new engine plugs into.

Each entry names the engine's settings dataclass (the ``sim`` group's schema for its presets,
``conf/sim/<preset>.yaml``) and its ``PhysicsBackend``, as import paths, so an engine's module
(and the engine itself) is imported only when a world of it is built. A new engine is a new
backend module, its settings class, an entry here and its preset files.
"""

from __future__ import annotations

import importlib

from nao_lab.errors import NaoLabError
from nao_lab.robot.model import RobotModel
from nao_lab.sim.backend import PhysicsBackend

# engine -> (settings class, backend class), as "module:name"
ENGINES: dict[str, tuple[str, str]] = {
    "pybullet": ("nao_lab.sim.pybullet_backend:PybulletSettings", "nao_lab.sim.pybullet_backend:PybulletBackend"),
    "mujoco": ("nao_lab.sim.mujoco_backend:MujocoSettings", "nao_lab.sim.mujoco_backend:MujocoBackend"),
}


def _load(path: str):
    module, name = path.split(":")
    return getattr(importlib.import_module(module), name)


def _entry(engine: str) -> tuple[str, str]:
    if engine not in ENGINES:
        raise NaoLabError(f"sim.engine={engine!r} is not an engine: choose one of {', '.join(ENGINES)}")
    return ENGINES[engine]


def settings_class(engine: str) -> type:
    """The settings dataclass of ``engine``."""
    return _load(_entry(engine)[0])


def make_backend(robot: RobotModel, settings, ball: bool = False) -> PhysicsBackend:
    """A world of ``settings.engine`` holding ``robot`` (and the ball)."""
    entry = _entry(settings.engine)
    if not isinstance(settings, _load(entry[0])):
        raise TypeError(f"sim.engine={settings.engine!r} needs {entry[0]}, not {type(settings).__name__}")
    return _load(entry[1])(robot, settings, ball=ball)
