"""A slot get-up played as a policy's joint targets, one cycle at a time: the teacher that
behaviour cloning imitates (``optimiser.teachers``) and the reference motion a residual policy
corrects (``optimiser.action_mode=residual``)."""

from __future__ import annotations

import numpy as np

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import PoseMove, SlotPlayer
from nao_lab.sim.poses import named_joint_angles


class SlotTeacher:
    """A slot get-up as a policy would send it in a policy environment: the behaviour's targets
    cycle by cycle, then the move to ``after_pose`` as the slot task makes it (``GetUpTask.run``)."""

    def __init__(self, behaviour, after_pose: str, after_move: str) -> None:
        self.behaviour, self.after_pose, self.after_move = behaviour, after_pose, after_move
        self._player: SlotPlayer | None = None
        self._after: PoseMove | None = None

    @staticmethod
    def from_xml(text: str, robot, where: str) -> "SlotTeacher":
        """From a behaviour file's text, played with the after-pose and move the file records."""
        behaviour = xml_io.loads(text, robot, where)
        rec = behaviour.recorded or {}
        return SlotTeacher(behaviour, rec.get("task.after_pose", "zero"), rec.get("task.after_move", "harmonised"))

    def start(self, env) -> None:
        """At the episode's first cycle (after ``env.reset``)."""
        robot = env.robot
        if self._after is None:
            self._after = PoseMove.for_robot(robot, np.degrees(named_joint_angles(robot, self.after_pose)),
                                             env.sim.cycle, self.after_move)
            self._idx = np.array([robot.joint_names.index(n) for n in env.action_joints])
        self._after.reset()
        self._player = SlotPlayer(self.behaviour, robot, env.sim.cycle)
        self._player.start(np.radians(env.sim.last.q))

    def targets(self, env) -> np.ndarray:
        """This cycle's targets (deg) of the environment's action joints, within their ranges
        (advances the behaviour's clock: once a cycle)."""
        p, sim = self._player, env.sim
        full = np.degrees(p.targets()) if not p.done else self._after.targets(sim.last.q, sim.in_flight_deg)
        return np.clip(full[self._idx], env.action_space.low, env.action_space.high)
