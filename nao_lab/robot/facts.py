"""The SimSpark NAO's numbers, transcribed from the league server's model files.

Source: rcssserver3d 0.7.3 ``data/rsg/agent/nao/{nao_hetero,naoneckhead,naoarm,naoleg,naolegtoe}.rsg``
and ``rcssserver3d/naorobottypes.rb`` (as restated in the project's fact sheet
``shared/reference/nao_model.yaml``). Users do not have that sheet, so every number the
model needs lives here; ``tests/robot`` compares this file against the sheet where it exists.

All positions are in the server's *rsg frame* (x = robot right, y = forward, z = up,
origin at the torso centre, zero pose) exactly as the rsg files write them; ``model.py``
turns them into the URDF frame (x forward, y left). ``LR`` stands for the rsg's LRFactor:
+1 for the right limb, -1 for the left.
"""

from __future__ import annotations


# pi as the rsg files write it, so the speed cap matches the server to the last digit.
RSG_PI = 3.14159265
MAX_JOINT_SPEED = RSG_PI * 351.77 / 180.0  # rad/s, every joint unless a type overrides it
MAX_MOTOR_TORQUE = 10.0  # N*m, hingejoint.rsg FMax, every joint
# m: the head's height standing in the zero pose that every type's get-up is judged against (type 0's,
# the dissertation's h; types 1 and 3 stand taller, so they reach it sooner)
STANDING_HEAD_HEIGHT = 0.54

# Body sizes (rsg x, y, z extents, m) and masses (kg). Spheres: radius. Capsule: radius, cylinder length.
TORSO = {"box": (0.1, 0.1, 0.18), "mass": 1.2171}
NECK = {"capsule": (0.015, 0.08), "mass": 0.05, "rel_torso": (0.0, 0.0, 0.09)}
HEAD = {"sphere": 0.065, "mass": 0.35, "rel_neck": (0.0, 0.0, 0.065), "hj2_anchor_rel_head": (0.0, 0.0, -0.005)}

SHOULDER = {"sphere": 0.01, "mass": 0.07}
UPPER_ARM = {"box": (0.07, 0.08, 0.06), "mass": 0.15}
ELBOW = {"sphere": 0.01, "mass": 0.035}
LOWER_ARM = {"box": (0.05, 0.11, 0.05), "mass": 0.2}
HIP1 = {"sphere": 0.01, "mass": 0.09}
HIP2 = {"sphere": 0.01, "mass": 0.125}
THIGH = {"box": (0.07, 0.07, 0.14), "mass": 0.275}
SHANK = {"box": (0.08, 0.07, 0.11), "mass": 0.225}
ANKLE = {"sphere": 0.01, "mass": 0.125}
FOOT = {"box": (0.08, 0.16, 0.02), "mass": 0.2}
TOE_THICKNESS = 0.01  # naolegtoe.rsg

# Relative offsets (rsg frame) that do not depend on the robot type; f(LR) where marked.
SHOULDER_REL_TORSO = lambda lr: (lr * 0.098, 0.0, 0.075)  # noqa: E731
UPPER_ARM_REL_SHOULDER = lambda lr: (lr * 0.01, 0.02, 0.0)  # noqa: E731
ELBOW_REL_UPPER_ARM_XZ = lambda lr: (lr * -0.01, 0.009)  # noqa: E731  (y is per type)
LOWER_ARM_REL_ELBOW = (0.0, 0.05, 0.0)
HIP1_REL_TORSO_Y = -0.01
THIGH_REL_HIP2_Y = 0.01
SHANK_REL_THIGH = (0.0, 0.005, -0.125)
KNEE_ANCHOR_REL_SHANK = (0.0, -0.01, 0.045)
ANKLE_REL_SHANK_Y = -0.01
FOOT_REL_ANKLE = (0.0, 0.03, -0.04)
ANKLE_ROLL_ANCHOR_REL_ANKLE = (0.0, 0.0, -0.005)  # lj6 sits 5 mm below lj5 (naoleg.rsg)

# Hinges: (perceptor stem, effector stem, Aldebaran name stem, rsg axis f(LR), range f(LR) in degrees).
# Ranges for L/R pairs follow the rsg's c1 + LR * c2 construction; written out here per side.
HEAD_JOINTS = [
    ("hj1", "he1", "HeadYaw", (0.0, 0.0, 1.0), (-120.0, 120.0)),
    ("hj2", "he2", "HeadPitch", (1.0, 0.0, 0.0), (-45.0, 45.0)),
]
ARM_JOINTS = {
    # stem: (effector stem, name, axis(lr), left range, right range)
    "aj1": ("ae1", "ShoulderPitch", lambda lr: (1.0, 0.0, 0.0), (-120.0, 120.0), (-120.0, 120.0)),
    "aj2": ("ae2", "ShoulderRoll", lambda lr: (0.0, 0.0, 1.0), (-1.0, 95.0), (-95.0, 1.0)),
    "aj3": ("ae3", "ElbowYaw", lambda lr: (0.0, 1.0, 0.0), (-120.0, 120.0), (-120.0, 120.0)),
    "aj4": ("ae4", "ElbowRoll", lambda lr: (0.0, 0.0, 1.0), (-90.0, 1.0), (-1.0, 90.0)),
}
LEG_JOINTS = {
    "lj1": ("le1", "HipYawPitch", lambda lr: (-0.7071, 0.0, lr * 0.7071), (-90.0, 1.0), (-90.0, 1.0)),
    "lj2": ("le2", "HipRoll", lambda lr: (0.0, 1.0, 0.0), (-25.0, 45.0), (-45.0, 25.0)),
    "lj3": ("le3", "HipPitch", lambda lr: (1.0, 0.0, 0.0), (-25.0, 100.0), (-25.0, 100.0)),
    "lj4": ("le4", "KneePitch", lambda lr: (1.0, 0.0, 0.0), (-130.0, 1.0), (-130.0, 1.0)),
    "lj5": ("le5", "AnklePitch", lambda lr: (1.0, 0.0, 0.0), (-45.0, 75.0), (-45.0, 75.0)),
    "lj6": ("le6", "AnkleRoll", lambda lr: (0.0, 1.0, 0.0), (-45.0, 25.0), (-25.0, 45.0)),
    "lj7": ("le7", "ToePitch", lambda lr: (1.0, 0.0, 0.0), (-1.0, 70.0), (-1.0, 70.0)),
}

# The five heterogeneous types (naorobottypes.rb). Everything else equals type 0.
HETERO_TYPES = {
    0: dict(hip1_x=0.055, hip1_z=-0.115, thigh_z=-0.04, ankle_z=-0.055, elbow_y=0.07,
            lj5_speed=6.1395, lj6_speed=6.1395, toe_length=None),
    1: dict(hip1_x=0.055, hip1_z=-0.115, thigh_z=-0.05832, ankle_z=-0.07332, elbow_y=0.10664,
            lj5_speed=6.1395, lj6_speed=6.1395, toe_length=None),
    2: dict(hip1_x=0.055, hip1_z=-0.115, thigh_z=-0.04, ankle_z=-0.055, elbow_y=0.07,
            lj5_speed=8.80667, lj6_speed=3.47234, toe_length=None),
    3: dict(hip1_x=0.072954143, hip1_z=-0.115, thigh_z=-0.067868424, ankle_z=-0.082868424,
            elbow_y=0.125736848, lj5_speed=6.1395, lj6_speed=6.1395, toe_length=None),
    4: dict(hip1_x=0.055, hip1_z=-0.115, thigh_z=-0.04, ankle_z=-0.055, elbow_y=0.07,
            lj5_speed=6.1395, lj6_speed=6.1395, toe_length=0.035517656),
}

# FC Portugal's joint order (its ids 0..21, 22/23 toes): the order nao-lab uses everywhere.
FCP_ORDER = [
    "hj1", "hj2",
    "llj1", "rlj1", "llj2", "rlj2", "llj3", "rlj3", "llj4", "rlj4", "llj5", "rlj5", "llj6", "rlj6",
    "laj1", "raj1", "laj2", "raj2", "laj3", "raj3", "laj4", "raj4",
    "llj7", "rlj7",
]
# FCP's "symmetry-fixed" convention flips these raw server joints (fcp/SOURCE.md).
FCP_SIGN_FLIPPED = {"rlj2", "rlj6", "raj2", "laj3", "laj4"}


# Drag (dragcontroller.rsg): every body, every step.
BODY_DRAG_LINEAR = 0.01  # N*s/m
BODY_DRAG_ANGULAR = 0.01  # N*m*s/rad
# Ball (naosoccersim.rb, ball.rsg).
BALL_RADIUS = 0.042
BALL_MASS = 0.026
BALL_DRAG_LINEAR = 0.01
BALL_DRAG_ANGULAR = 5.0e-5
BALL_BOUNCE = 0.8  # restitution of the ball's contacts (ground and robot alike: ODE takes the surface that enables bounce)
BALL_MIN_BOUNCE_SPEED = 0.8  # m/s: slower impacts do not bounce (ball.rsg min_bounce_vel)

# ODE contact surfaces (contactjointhandler.rsg, ball.rsg, soccer.rsg; odecontactjointhandler.cpp
# mixes a pair by averaging what both surfaces set and taking the one that sets it otherwise; mu is
# infinite everywhere). (soft ERP or None, soft CFM or None, force-dependent slip m/(N*s)).
# The field's two-argument setContactSlip is ignored (its comment), leaving the default 5e-3, and its
# CFM mode is never switched on, so its 0.01 is unused.
SURFACE_ROBOT = (0.6, 1e-4, 5e-3)
SURFACE_FIELD = (0.2, None, 5e-3)
SURFACE_BALL = (0.5, 0.05, 0.6)
WORLD_CFM = 1e-5  # spark.rb $physicsGlobalCFM: every joint row, the motors included
CONTACT_SURFACE_LAYER = 0.001  # m of penetration ODE leaves uncorrected (spark.rb)
CYCLE = 0.02  # s: the league's agent cycle (50 Hz), the server's one dWorldStep per cycle (odeworld.cpp)


def mix_surfaces(a: tuple, b: tuple) -> tuple[float, float, float]:
    """The ODE parameters of a contact between surfaces ``a`` and ``b``, as the server mixes them."""
    def mix(x, y, default):
        if x is None and y is None:
            return default
        if x is None or y is None:
            return x if y is None else y
        return (x + y) / 2
    return mix(a[0], b[0], 0.2), mix(a[1], b[1], WORLD_CFM), mix(a[2], b[2], 0.0)


GRAVITY = 9.81
