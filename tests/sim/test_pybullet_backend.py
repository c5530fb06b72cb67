"""What only pybullet needs checked: its impulse cap with substeps, its link states, its contact
settings, its ball (what every engine must do is in test_backends.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nao_lab.robot import build_robot
from nao_lab.sim.backend import StartState
from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings


def _backend(type_id=0, **kw):
    r = build_robot(type_id)
    return r, PybulletBackend(r, PybulletSettings(**kw))


def _place_in_air(r, b, q):
    b.place(StartState((0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0), tuple(q)))
    return b.state()


@pytest.mark.parametrize("time_step", [0.02, 0.005])
def test_motor_torque_cap_is_ten_newton_metres_whatever_the_substeps(time_step):
    """A joint commanded far beyond reach accelerates at (at most) 10 N*m over its inertia.

    Checks the workaround for pybullet's impulse cap (outer step x force) with substeps.
    """
    r, b = _backend(time_step=time_step, drag="off")
    try:
        idx = r.joint_names.index("hj1")  # head yaw: neck + head turning about the vertical
        q = np.zeros(len(r.joints))
        q[idx] = r.joint["hj1"].lower + 0.01  # room to accelerate for a whole cycle before the stop
        _place_in_air(r, b, q)
        speeds = np.zeros(len(r.joints))
        speeds[idx] = 1000.0
        b.set_joint_speeds(speeds)
        b.step_cycle()
        omega = b.state().qd[idx]
        inertia = r.body["neck"].inertia[2] + r.body["head"].inertia[2]
        assert omega == pytest.approx(10.0 * 0.02 / inertia, rel=0.1)
    finally:
        b.close()


def test_settings_refuse_a_time_step_that_does_not_divide_the_cycle():
    with pytest.raises(ValueError, match="divide the control cycle"):
        PybulletSettings(time_step=0.003)


def test_compiled_chain_matches_pybullets_link_states():
    """Box poses, head position and the fastest body's speed, against pybullet's own numbers."""
    import pybullet as pb

    r, b = _backend()
    rng = np.random.default_rng(0)
    try:
        b.place(StartState((0, 0, 0.6), (0.1, 0.2, 0.0, 0.97), tuple(rng.uniform(-0.5, 0.5, len(r.joints)))))
        speeds = rng.uniform(-5, 5, len(r.joints))
        for _ in range(5):
            b.set_joint_speeds(speeds)
            b.step_cycle()
        st = b.state()
        link_of = {pb.getJointInfo(b._robot, i, physicsClientId=b._client)[12].decode(): i
                   for i in range(pb.getNumJoints(b._robot, physicsClientId=b._client))}
        fastest = 0.0
        for name, link in link_of.items():
            ls = pb.getLinkState(b._robot, link, computeLinkVelocity=1, computeForwardKinematics=1,
                                 physicsClientId=b._client)
            fastest = max(fastest, np.linalg.norm(ls[6]))
            if name in b.box_names:
                k = b.box_names.index(name)
                assert st.box_pos[k] == pytest.approx(ls[0], abs=1e-6), name
                rot = np.array(pb.getMatrixFromQuaternion(ls[1])).reshape(3, 3)
                assert st.box_rot[k] == pytest.approx(rot, abs=1e-6), name
            if name == "head":
                assert st.head_pos == pytest.approx(ls[0], abs=1e-6)
        assert st.max_link_speed == pytest.approx(max(fastest, np.linalg.norm(st.torso_lin_vel)), rel=1e-4)
    finally:
        b.close()


def test_a_fast_ball_rolls_as_its_drag_says():
    """Bullet caps a multibody's coordinate speeds at 100 rad/s (4.2 m/s for the rolling ball)
    unless lifted; with the server's drag alone a rolling ball's speed decays as
    exp(-k t), k = (c_lin + c_ang / r^2) / (m + I / r^2), so it stops after about v0 / k."""
    import pybullet as pb

    from nao_lab.robot import facts as F
    from nao_lab.robot import build_robot
    from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings

    b = PybulletBackend(build_robot(0), PybulletSettings(), ball=True)
    r, m = F.BALL_RADIUS, F.BALL_MASS
    k = (F.BALL_DRAG_LINEAR + F.BALL_DRAG_ANGULAR / r**2) / (m + 0.4 * m)
    v0 = 10.0
    b.place_ball((0.0, 5.0, r))
    pb.resetBaseVelocity(b._ball, [v0, 0, 0], [0, v0 / r, 0], physicsClientId=b._client)
    pos, cycles = b.roll_ball(0.01, 1000)
    b.close()
    assert pos[0] == pytest.approx(v0 / k, rel=0.03)  # 9.5 m, not the 4 m of a capped ball
    assert cycles * 0.02 == pytest.approx(math.log(v0 / 0.01) / k, rel=0.05)


def test_every_link_carries_the_presets_contact_settings():
    """A link's changeDynamics call that also names damping or the speed clamp (multibody-wide,
    base only) changes nothing: the links kept URDF's mu 0.5 until each got a call of its own."""
    import pybullet as pb

    from nao_lab.robot import build_robot
    from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings

    b = PybulletBackend(build_robot(0), PybulletSettings(lateral_friction=7.0), ball=True)
    c = b._client
    links = range(-1, pb.getNumJoints(b._robot, physicsClientId=c))
    friction = {pb.getDynamicsInfo(b._robot, i, physicsClientId=c)[1] for i in links}
    ground = pb.getDynamicsInfo(b._plane, -1, physicsClientId=c)[1]
    ball = pb.getDynamicsInfo(b._ball, -1, physicsClientId=c)[1]
    b.close()
    assert friction == {7.0} and ball == 7.0 and ground == 1.0  # Bullet multiplies: contacts get 7


@pytest.mark.parametrize("drop, bounces", [(0.5, True), (0.02, False)])
def test_the_ball_bounces_as_the_server_says(drop, bounces):
    """Restitution 0.8 for impacts faster than 0.8 m/s (ball.rsg), as the server's ODE takes it
    from the surface that enables bounce. Bullet multiplies restitutions, and with the ground
    at 0 the ball never bounced. A 0.46 m fall lands at 3 m/s and rebounds to about
    0.8^2 of its drop; a 2 cm fall lands at 0.63 m/s and stays down."""
    import pybullet as pb

    from nao_lab.robot import facts as F
    from nao_lab.robot import build_robot
    from nao_lab.sim.pybullet_backend import PybulletBackend, PybulletSettings

    b = PybulletBackend(build_robot(0), PybulletSettings(), ball=True)
    r = F.BALL_RADIUS
    b.place_ball((0.0, 5.0, r + drop))
    heights = []
    for _ in range(60):
        b.step_cycle()
        heights.append(pb.getBasePositionAndOrientation(b._ball, physicsClientId=b._client)[0][2] - r)
    b.close()
    landed = next(i for i, h in enumerate(heights) if h < 0.01)
    rebound = max(heights[landed:])
    if bounces:
        assert rebound == pytest.approx(F.BALL_BOUNCE**2 * drop, rel=0.2)
    else:
        assert rebound < 0.002


def test_a_parked_ball_leaves_the_robot_alone():
    """Out of play the ball rests far away on the ground; parked under the plane, Bullet threw it up
    under the robot while the start pose settled (it lifted a standing robot by 10 cm)."""
    from nao_lab.envs.nao_env import NaoEnv

    heights = []
    for ball in (False, True):
        env = NaoEnv(start_pose="standing_bent_knees", ball=ball)
        env.reset(seed=0)
        heights.append(float(env.sim.backend.state().torso_pos[2]))
        env.close()
    assert heights[1] == pytest.approx(heights[0], abs=1e-4)
