"""The league's NAO: bodies, hinges, ranges and speed caps of the five heterogeneous types."""

from nao_lab.robot.model import Body, Joint, RobotModel, build_robot

__all__ = ["Body", "Joint", "RobotModel", "build_robot"]
