"""The league engine's settings (the ``sim`` group's schema for ``conf/sim/league_mujoco.yaml``
and ``league.yaml``): which world, how long a placed robot settles, and the PD gains a behaviour's
targets are held with. Their own module, so the stances (``league_play``) and the simulator
(``league_sim``) read the same gains."""

from __future__ import annotations

from dataclasses import dataclass, replace
from enum import StrEnum
from typing import ClassVar

from nao_lab.errors import NaoLabError
from nao_lab.robot.facts import CYCLE
from nao_lab.settings import CONF, at_least, check_bounds, defaults_from, within


class LeagueWorld(StrEnum):
    lean = "lean"  # the server's physics without its text (LeanLink): the fast one
    in_process = "in_process"  # rcsssmj's own loop and text, no sockets
    server = "server"  # a real rcssservermj, started for this world: the league's judge



@dataclass(frozen=True)
@defaults_from("sim/league_mujoco")
class LeagueWorldSettings:
    """The ``sim`` group's schema for the league's engine (``conf/sim/league_mujoco.yaml``,
    ``league.yaml``, which document each)."""

    engine: str = CONF
    world: LeagueWorld = CONF
    settle: float = within(CONF, 0.0, 60.0)  # s a placed robot is held before its episode starts
    kp_legs: float = at_least(CONF)  # N m/rad
    kd_legs: float = at_least(CONF)  # N m s/rad
    kp_rest: float = at_least(CONF)
    kd_rest: float = at_least(CONF)
    poses: bool = CONF  # the lean world also reports every body's pose each cycle (what a recording draws)

    # the gains a behaviour may bring (behaviour.gains: searched with its slots), and what a behaviour
    # file records of how it is played (nao_lab.replay): the gains it sends
    GAINS: ClassVar[tuple[str, ...]] = ("kp_legs", "kd_legs", "kp_rest", "kd_rest")
    RECORDED: ClassVar[tuple[str, ...]] = GAINS

    def __post_init__(self) -> None:
        check_bounds(self, "sim")
        if self.engine != "league":
            raise ValueError(f"sim.engine={self.engine!r}: these are the league engine's settings")
        if not isinstance(self.world, LeagueWorld):
            if self.world not in LeagueWorld.__members__:
                raise ValueError(f"sim.world={self.world!r}: choose one of {', '.join(LeagueWorld.__members__)}")
            object.__setattr__(self, "world", LeagueWorld(self.world))

    @property
    def cycle(self) -> float:
        return CYCLE

    def recording(self) -> "LeagueWorldSettings":
        """These settings for a world a recorder watches: the lean world with every body's pose
        (the server reports only the torso's, so its episodes are drawn from the lean world)."""
        if self.world != LeagueWorld.lean:
            raise NaoLabError(f"recorder=rerun draws a league robot from the lean world (sim.world=lean), "
                              f"not sim.world={self.world.value}: it reports every body's pose")
        return replace(self, poses=True)
