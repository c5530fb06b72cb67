"""Named joint configurations and start poses.

Joint sets (FC Portugal lists its poses as changes from 0; its Fall_* keep Zero's arms down,
as the server traces show) are written in FC Portugal's convention (its ``behaviors/Poses.py``, as restated
in fcp/SOURCE.md) and converted to the server's raw signs, because its get-ups and kicks
start from and end in these poses.

Start poses: standing in the zero pose or FC Portugal's bent-knee stance, lying face up or
face down (placed, then settled), and a real fall from standing forward or backward (FC
Portugal's Fall_Front / Fall_Back targets tracked from its Zero pose until the robot lies
still), crouching and sitting (a policy's easier get-up starts: placed upright, held until still), optionally followed by FC Portugal's Get_Up state 0 (its Zero pose until reached and the
gyro calm: what its get-ups start from on the server, simspark_traces' ``getup_zero`` phase).
The simulator builds each one the first time it is asked for and snapshots it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from nao_lab.robot import facts as F
from nao_lab.robot.kinematics import body_poses
from nao_lab.robot.league_robots import LeagueRobotSpec
from nao_lab.robot.model import RobotModel

# FC Portugal poses: {fcp index: degrees in FCP's sign convention}; unlisted joints are 0.
FCP_POSES: dict[str, dict[int, float]] = {
    "zero": {},
    "fcp_zero": {14: -90, 15: -90, 18: 90, 19: 90},
    "bent_knees": {14: -90, 15: -90, 18: 90, 19: 90, 6: 30, 7: 30, 8: -60, 9: -60, 10: 30, 11: 30},
    "fall_back": {14: -90, 15: -90, 18: 90, 19: 90, 10: -20, 11: -20},
    "fall_front": {14: -90, 15: -90, 18: 90, 19: 90, 10: 45, 11: 45},
    # deep squat (for tests and the referee): thighs up, knees fully bent, arms down
    "squat": {14: -90, 15: -90, 18: 90, 19: 90, 6: 100, 7: 100, 8: -130, 9: -130, 10: 60, 11: 60},
    # a policy's easier get-up starts: crouched on flat feet (hip + knee + ankle = 0), and sitting on the
    # ground with the legs forward
    "crouch": {14: -90, 15: -90, 18: 90, 19: 90, 6: 60, 7: 60, 8: -120, 9: -120, 10: 60, 11: 60},
    "half_crouch": {14: -90, 15: -90, 18: 90, 19: 90, 6: 45, 7: 45, 8: -90, 9: -90, 10: 45, 11: 45},
    "sitting": {14: -90, 15: -90, 18: 90, 19: 90, 6: 90, 7: 90, 8: -10, 9: -10},
}


# the named joint sets as a choice (a task's after pose, say): checked when the config is composed
Pose = StrEnum("Pose", {name: name for name in FCP_POSES})
# the start poses as a choice (``env.start_pose``)
StartPoseName = StrEnum("StartPoseName", {name: name for name in (
    "standing_zero", "standing_bent_knees", "lying_face_up", "lying_face_down", "fall_back", "fall_forward",
    "fall_back_zero", "fall_forward_zero", "crouching", "half_crouching", "sitting")})


def fcp_to_raw(robot: RobotModel, fcp_deg: dict[int, float]) -> np.ndarray:
    """FC Portugal {index: degrees} -> raw server angles in radians, model order, clamped to range."""
    q = np.zeros(len(robot.joints))
    for j_idx, j in enumerate(robot.joints):
        deg = fcp_deg.get(j.index, 0.0)
        if j.name in F.FCP_SIGN_FLIPPED:
            deg = -deg
        q[j_idx] = np.clip(math.radians(deg), j.lower, j.upper)
    return q


def named_joint_angles(robot: RobotModel | LeagueRobotSpec, name: str) -> np.ndarray:
    """The named joint set's angles (rad, the robot's joint order); a league 2026 robot has its own
    zero and bent_knees (its ready stance: ``LeagueRobotSpec.pose_deg``)."""
    if isinstance(robot, LeagueRobotSpec):
        return np.radians(robot.pose_deg(str(name)))
    if name not in FCP_POSES:
        raise ValueError(f"unknown pose {name!r}: choose one of {', '.join(FCP_POSES)}")
    return fcp_to_raw(robot, FCP_POSES[name])


def stance_boxes(robot: RobotModel | LeagueRobotSpec, name: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The robot's ``box_half`` boxes in the named stance: (centre, rotation) relative to the torso,
    from its kinematics alone (a kick's placement is checked before any world is built)."""
    if isinstance(robot, LeagueRobotSpec):
        return robot.stance_boxes(str(name))
    poses = body_poses(robot, named_joint_angles(robot, name))
    torso = poses[robot.bodies[0].name][0]
    return {n: (poses[n][0] - torso, poses[n][1]) for n in robot.box_half}


@dataclass(frozen=True)
class StartPose:
    """How to reach a start pose: place the robot, then (optionally) track targets until still."""

    name: str
    joints: str  # named joint set placed at the start
    pitch: float = 0.0  # torso rotation about y at placement, rad (+ = face down)
    settle_joints: str | None = None  # joint set tracked while settling (default: ``joints``)
    # s at least; every pose settles a little so the snapshot holds the ground contacts
    # (pybullet restores contact manifolds only from a state saved after a step).
    settle_time: float = 0.1
    until_still: bool = False  # keep going (up to max_time) until the torso is still
    max_time: float = 0.0
    drop: float = 0.001  # m of clearance at placement
    # then, lying still, track this joint set until reached and calm (FC Portugal's Get_Up state 0)
    ready_joints: str | None = None


# FC Portugal's Get_Up state 0 (its Get_Up behaviour; the server traces' getup_zero phase): its Zero
# pose until every joint is within READY_TOLERANCE of it, then READY_CALM_CYCLES cycles in a row with
# every gyro axis under READY_CALM_GYRO; at most READY_MAX_CYCLES.
READY_TOLERANCE = 0.012  # deg
READY_CALM_GYRO = 10.0  # deg/s
READY_CALM_CYCLES = 4
READY_MAX_CYCLES = 100


START_POSES: dict[str, StartPose] = {
    "standing_zero": StartPose("standing_zero", "zero"),
    "standing_bent_knees": StartPose("standing_bent_knees", "bent_knees", settle_time=0.2),
    "lying_face_up": StartPose("lying_face_up", "fcp_zero", pitch=-math.pi / 2, settle_time=1.0, until_still=True, max_time=3.0, drop=0.01),
    "lying_face_down": StartPose("lying_face_down", "fcp_zero", pitch=math.pi / 2, settle_time=1.0, until_still=True, max_time=3.0, drop=0.01),
    "fall_back": StartPose("fall_back", "fcp_zero", settle_joints="fall_back", settle_time=1.0, until_still=True, max_time=4.0),
    "fall_forward": StartPose("fall_forward", "fcp_zero", settle_joints="fall_front", settle_time=1.0, until_still=True, max_time=4.0),
    "fall_back_zero": StartPose("fall_back_zero", "fcp_zero", settle_joints="fall_back", settle_time=1.0, until_still=True,
                                max_time=4.0, ready_joints="fcp_zero"),
    "fall_forward_zero": StartPose("fall_forward_zero", "fcp_zero", settle_joints="fall_front", settle_time=1.0,
                                   until_still=True, max_time=4.0, ready_joints="fcp_zero"),
    "crouching": StartPose("crouching", "crouch", settle_time=0.5, until_still=True, max_time=3.0),
    "half_crouching": StartPose("half_crouching", "half_crouch", settle_time=0.5, until_still=True, max_time=3.0),
    "sitting": StartPose("sitting", "sitting", settle_time=0.5, until_still=True, max_time=3.0, drop=0.01),
}


assert set(START_POSES) == {p.value for p in StartPoseName}


# a league 2026 robot's starts, the monitor's placements (nao_lab.sim.league_play.placement): the pose
# -> (the side it is laid on, None: on its feet; the stance held while it settles)
LEAGUE_STARTS: dict[str, tuple[str | None, str]] = {
    "standing_zero": (None, "zero"), "standing_bent_knees": (None, "ready"),
    "lying_face_up": ("back", "limp"), "fall_back": ("back", "limp"),
    "lying_face_down": ("front", "limp"), "fall_forward": ("front", "limp")}


def check_start(robot, name: str, key: str = "env.start_pose") -> None:
    """Refuse (``ValueError``, naming ``key``) a start pose the robot cannot start from."""
    start_pose(name)
    if isinstance(robot, LeagueRobotSpec) and name not in LEAGUE_STARTS:
        raise ValueError(f"{key}: {robot.name} cannot start from {name} (the league's monitor places it: "
                         f"{', '.join(LEAGUE_STARTS)})")


def start_pose(name: str) -> StartPose:
    if name not in START_POSES:
        raise ValueError(f"unknown start pose {name!r}: choose one of {', '.join(START_POSES)}")
    return START_POSES[name]
