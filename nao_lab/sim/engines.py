"""The physics engines, keyed by ``sim.engine``: the one seam a new engine plugs into.

Each entry is the engine's settings dataclass (the ``sim`` group's schema for its presets,
``conf/sim/<preset>.yaml``) and what builds a robot's simulator from them: a NAO engine's
``PhysicsBackend`` wrapped in the emulated league server (``Simulator``), several of those with each
trial on one (``EnsembleSimulator``), the NAO's real league server (``SimsparkSimulator``), or the league's 2026 worlds for its own robots (``LeagueSimulator``).
A new engine is a new module (its settings class
and its backend or simulator), an entry here and its preset files.
"""

from __future__ import annotations

from typing import Any

from nao_lab.errors import NaoLabError
from nao_lab.robot.league_robots import LeagueRobotSpec
from nao_lab.robot.model import RobotModel
from nao_lab.sim.backend import PhysicsBackend
from nao_lab.sim.ensemble import EnsembleSettings, EnsembleSimulator
from nao_lab.sim.league_settings import LeagueWorldSettings
from nao_lab.sim.mujoco_backend import MujocoBackend, MujocoSettings
from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simspark_server import find_server
from nao_lab.sim.simspark_sim import SimsparkSettings, SimsparkSimulator
from nao_lab.sim.simulator import PHYSICS_KEYS, ServerSettings, Simulator


def _nao_world(backend: type):
    def build(robot, settings, referee: RefereeSettings, server: ServerSettings, ball: bool) -> Simulator:
        return Simulator(robot, backend(robot, settings, ball=ball), referee, server)
    build.backend = backend
    return build


def _league_world(robot, settings, referee: RefereeSettings, server: ServerSettings, ball: bool):
    from nao_lab.sim.league_sim import LeagueSimulator  # its links start the league's interpreter: only when asked

    return LeagueSimulator(robot, settings, server, ball=ball)


def _simspark_world(robot, settings, referee: RefereeSettings, server: ServerSettings, ball: bool):
    return SimsparkSimulator(robot, settings, referee, server, ball=ball)


def _members(settings: EnsembleSettings) -> list:
    """An ensemble's members' settings, each its engine's preset (the settings class's defaults are its file's)."""
    out = []
    for name in settings.members:
        if name not in ENGINES or not hasattr(ENGINES[name][2], "backend"):
            raise NaoLabError(f"sim.members names {name!r}, not a NAO engine with a backend: choose among "
                              f"{', '.join(e for e, (_, _, b) in ENGINES.items() if hasattr(b, 'backend'))}")
        out.append(ENGINES[name][0]())
    return out


def _ensemble_world(robot, settings, referee: RefereeSettings, server: ServerSettings, ball: bool):
    return EnsembleSimulator([make_simulator(robot, m, referee, server, ball) for m in _members(settings)])


# engine -> (settings class, the robots it holds, simulator builder)
ENGINES: dict[str, tuple[type, type, Any]] = {
    "pybullet": (PybulletSettings, RobotModel, _nao_world(PybulletBackend)),
    "mujoco": (MujocoSettings, RobotModel, _nao_world(MujocoBackend)),
    "league": (LeagueWorldSettings, LeagueRobotSpec, _league_world),
    "simspark": (SimsparkSettings, RobotModel, _simspark_world),
    "ensemble": (EnsembleSettings, RobotModel, _ensemble_world),
}
# engine -> what says, in one line, that its server is not installed (before any worker is started)
INSTALLED: dict[str, Any] = {"simspark": lambda settings: find_server(settings.root)}
PRESETS_FOR = {RobotModel: "sim=pybullet, pybullet_fast, mujoco, ensemble or simspark", LeagueRobotSpec: "sim=league_mujoco or league"}


def _entry(engine: str) -> tuple[type, type, Any]:
    if engine not in ENGINES:
        raise NaoLabError(f"sim.engine={engine!r} is not an engine: choose one of {', '.join(ENGINES)}")
    return ENGINES[engine]


def settings_class(engine: str) -> type:
    """The settings dataclass of ``engine``."""
    return _entry(engine)[0]


def check_robot(robot, settings) -> None:
    """Refuse, in one line, a robot the engine cannot hold (a T1 on a NAO engine, a NAO on the league's),
    and an engine whose server is not installed."""
    _, holds, _ = _entry(settings.engine)
    if not isinstance(robot, holds):
        name = getattr(robot, "name", None) or f"NAO type {robot.type_id}"
        raise NaoLabError(f"sim.engine={settings.engine} cannot hold {name}: play it on "
                          f"{PRESETS_FOR[type(robot)]}")
    if isinstance(settings, EnsembleSettings):
        _members(settings)
    if settings.engine in INSTALLED:
        INSTALLED[settings.engine](settings)


def check_noise(settings, server: ServerSettings) -> None:
    """Refuse, in one line, a world's noise (``server.noise_mass`` ...) the engine cannot play: a real
    server's physics is its own, and Bullet's rigid contacts have no softness to perturb."""
    if isinstance(settings, EnsembleSettings):  # each member plays the trials' worlds
        for m in _members(settings):
            check_noise(m, server)
        return
    can = getattr(type(settings), "PERTURBS", ())
    wrong = [k for k in PHYSICS_KEYS if getattr(server, k) > 0 and k not in can]
    if wrong:
        where = f"perturbs only {', '.join(can)}" if can else "plays its own physics, unperturbed"
        raise NaoLabError(f"{', '.join(wrong)} > 0 on sim.engine={settings.engine}, which {where}: "
                          "set them to 0 (or play on sim=mujoco)")


def make_simulator(robot, settings, referee: RefereeSettings, server: ServerSettings, ball: bool = False):
    """The simulator of ``settings.engine`` holding ``robot`` (and the ball)."""
    cls, _, build = _entry(settings.engine)
    if not isinstance(settings, cls):
        raise TypeError(f"sim.engine={settings.engine!r} needs {cls.__name__}, not {type(settings).__name__}")
    check_robot(robot, settings)
    check_noise(settings, server)
    return build(robot, settings, referee, server, ball)


def make_backend(robot: RobotModel, settings, ball: bool = False) -> PhysicsBackend:
    """A NAO world of ``settings.engine`` holding ``robot`` (and the ball), without the server around it."""
    cls, _, build = _entry(settings.engine)
    if not isinstance(settings, cls) or not hasattr(build, "backend"):
        raise TypeError(f"sim.engine={settings.engine!r} has no NAO backend for {type(settings).__name__}")
    return build.backend(robot, settings, ball=ball)
