"""The robots: the league's NAO (five heterogeneous types) and its 2026 robots (T1, K1)."""

from functools import lru_cache

from nao_lab.robot.league_robots import LeagueRobotSpec, read_league_robot
from nao_lab.robot.model import Body, Joint, RobotModel, build_robot

__all__ = ["Body", "Joint", "LeagueRobotSpec", "RobotModel", "build_robot", "robot_of"]


@lru_cache(maxsize=None)
def robot_of(key: int | str) -> RobotModel | LeagueRobotSpec:
    """The robot a key names (``type_id``: a NAO's heterogeneous type 0..4, or a league 2026
    robot's model, T1 or K1): what a worker builds its robot from. Read once per process."""
    if isinstance(key, str) and not key.isdigit():
        return read_league_robot(key)
    return build_robot(int(key))
