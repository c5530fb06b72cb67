"""The physics engines, keyed by ``sim.engine``: the one seam a new engine plugs into.

Each entry is the engine's settings dataclass (the ``sim`` group's schema for its presets,
``conf/sim/<preset>.yaml``) and its ``PhysicsBackend``. A new engine is a new backend module
(its settings class and its backend), an entry here and its preset files.
"""

from __future__ import annotations

from nao_lab.errors import NaoLabError
from nao_lab.robot.model import RobotModel
from nao_lab.sim.backend import PhysicsBackend
from nao_lab.sim.mujoco_backend import MujocoBackend, MujocoSettings
from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings

# engine -> (settings class, backend class)
ENGINES: dict[str, tuple[type, type]] = {
    "pybullet": (PybulletSettings, PybulletBackend),
    "mujoco": (MujocoSettings, MujocoBackend),
}


def _entry(engine: str) -> tuple[type, type]:
    if engine not in ENGINES:
        raise NaoLabError(f"sim.engine={engine!r} is not an engine: choose one of {', '.join(ENGINES)}")
    return ENGINES[engine]


def settings_class(engine: str) -> type:
    """The settings dataclass of ``engine``."""
    return _entry(engine)[0]


def make_backend(robot: RobotModel, settings, ball: bool = False) -> PhysicsBackend:
    """A world of ``settings.engine`` holding ``robot`` (and the ball)."""
    cls, backend = _entry(settings.engine)
    if not isinstance(settings, cls):
        raise TypeError(f"sim.engine={settings.engine!r} needs {cls.__name__}, not {type(settings).__name__}")
    return backend(robot, settings, ball=ball)
