"""What every physics backend must do, checked on each (``nao_lab.sim.engines``): bodies where
the fact sheet puts them, the robot standing and resting in the ground as the contacts say, the
motors' torque cap and the league's speed clamp and delay, exact restores, the same episode for
the same seed, the start poses (lying, fallen, FC Portugal's Get_Up state 0) and the sensors, the
ball's drag, friction (sliding to rolling) and bounce, and the tasks running unchanged."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from nao_lab.config import preset
from nao_lab.robot import build_robot
from nao_lab.robot import facts as F
from nao_lab.robot.kinematics import axis_angle
from nao_lab.robot.model import RobotModel
from nao_lab.sim import mujoco_backend as MB
from nao_lab.sim.backend import StartState
from nao_lab.sim.engines import ENGINES, make_backend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings, Simulator
from tests.conftest import shared_file

PRESETS = {"pybullet": "pybullet", "mujoco": "mujoco"}  # engine -> its preset in conf/sim
# every NAO engine with a physics backend is in the suite (the league's is the league's own:
# tests/sim/test_league_*.py; the NAO's real server has no backend: tests/sim/test_simspark.py)
assert set(PRESETS) == {e for e, (_, holds, build) in ENGINES.items()
                        if holds is RobotModel and hasattr(build, "backend")}, "every engine is in the suite"


@pytest.fixture(params=sorted(PRESETS))
def engine(request):
    return request.param


def _ode_contacts_reference(self, inv_dt: float) -> None:
    """The backend's ``_ode_contacts`` (a numba kernel) in readable numpy, compared below: J v' = c - CFM f per row,
    i.e. R = CFM / h and aref = (c - J v) / h. Normal: c = ERP (depth - layer) / h, or the
    bounce -e v_n if the ball comes in faster than its minimum; tangents: c = 0, CFM = slip."""
    d, first = self.data, len(self._motor_rows)
    n = d.nefc
    rows = np.flatnonzero(d.efc_type[first:n] == MB._ELLIPTIC) + first
    if not rows.size:
        return
    ids = d.efc_id[rows]
    normal = np.ones(len(rows), bool)
    normal[1:] = ids[1:] != ids[:-1]  # a contact's rows: its normal, then its two tangents
    g = d.contact.geom[ids]
    erp, cfm, slip, bounce, min_bounce = self._pairs[self._surface[g[:, 0]], self._surface[g[:, 1]]].T
    vel = d.efc_vel[rows]
    depth = np.maximum(-d.efc_pos[rows] - F.CONTACT_SURFACE_LAYER, 0.0)
    c = erp * depth * inv_dt
    c = np.where(-vel > min_bounce, np.maximum(c, -bounce * vel), c)
    c = np.where(normal, c, 0.0)
    R = np.where(normal, cfm, slip) * inv_dt
    d.efc_aref[rows] = (c - vel) * inv_dt
    d.efc_R[rows] = R
    d.efc_D[rows] = 1.0 / R
    # MuJoCo's elliptic cone is continuous only if a tangent row's D is its normal's times
    # (friction / cone mu)^2: the cone's mu follows from the two R (the Coulomb bound stays
    # the geoms' friction, _ODE_MU)
    con = ids[normal]
    d.contact.mu[con] = d.contact.friction[con, 0] * np.sqrt(slip[normal] / cfm[normal])


def _velocities_reference(self) -> tuple[np.ndarray, np.ndarray]:
    """The backend's ``_velocities`` (a numba kernel) in numpy, compared below."""
    d = self.data
    cvel = d.cvel[self._bodies]  # (angular, linear) at the tree's centre of mass
    w, r = cvel[:, :3], d.xipos[self._bodies] - d.subtree_com[self._torso]
    a, b = [1, 2, 0], [2, 0, 1]  # the cross product's index pairs
    return cvel[:, 3:] + w[:, a] * r[:, b] - w[:, b] * r[:, a], w


def _backend(engine, type_id=0, ball=False, **changes):
    from dataclasses import replace

    r = build_robot(type_id)
    return r, make_backend(r, replace(preset("sim", PRESETS[engine]), **changes), ball=ball)


def _simulator(engine, ball=False):
    r, b = _backend(engine, ball=ball)
    return r, b, Simulator(r, b, RefereeSettings(penalty="record"), ServerSettings())


def _place_in_air(b, q):
    b.place(StartState((0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0), tuple(q)))
    return b.state()


def _first_collider_below(r, body):
    """The nearest body at or below ``body`` whose pose RawState reports (a box, or the head)."""
    frontier = [body]
    while frontier:
        name = frontier.pop(0)
        if r.body[name].collider and (r.body[name].shape == "box" or name == "head"):
            return name
        frontier += [j.child for j in r.joints if j.parent == name]
    return None


def test_each_joint_turns_its_child_as_the_fact_sheet_says(engine):
    """Move one joint by +20 deg; its child's box centre moves as a rotation about the sheet's axis."""
    sheet = {j["perceptor"]: j for j in yaml.safe_load(shared_file("reference", "nao_model.yaml").read_text())
             ["joints"]["list"]}
    r, b = _backend(engine)
    names = list(b.box_names) + ["head"]
    try:
        for j_idx, j in enumerate(r.joints):
            spec, child = sheet[j.name], _first_collider_below(r, j.child)
            if child is None:
                continue
            q = np.zeros(len(r.joints))
            q[j_idx] = np.radians(20)
            st = _place_in_air(b, q)
            got = st.head_pos if child == "head" else st.box_pos[names.index(child)]
            anchor, centre = np.array(spec["anchor_urdf"]), np.array(r.body[child].centre)
            axis = np.array(spec["axis_urdf"]) / np.linalg.norm(spec["axis_urdf"])
            expected = anchor + axis_angle(axis, np.radians(20)) @ (centre - anchor)
            assert got - np.array([0, 0, 1.0]) == pytest.approx(expected, abs=1e-4), (j.name, child)
    finally:
        b.close()


@pytest.mark.parametrize("type_id", [0, 1, 3, 4])
def test_standing_in_the_zero_pose(engine, type_id):
    r, b = _backend(engine, type_id)
    try:
        b.place(StartState((0, 0, r.torso_height_zero_pose), (0, 0, 0, 1), (0.0,) * len(r.joints)))
        for _ in range(10):
            b.step_cycle()
        st = b.state()
        assert st.torso_pos[2] == pytest.approx(r.torso_height_zero_pose, abs=0.002)
        assert st.head_pos[2] == pytest.approx(r.head_height_zero_pose, abs=0.002)
        feet, lowest = st.contacts()
        assert set(feet) >= {"lfoot", "rfoot"} and lowest > -0.005 and st.touching()
        total = sum(f[2] for _, f in feet.values())
        assert total == pytest.approx(r.total_mass * 9.81, rel=0.15)  # the feet carry the robot, pushed up
    finally:
        b.close()


def test_holding_the_bent_knee_stance_for_three_seconds(engine):
    """The league's speed-0 motors hold a loaded pose (the server's head: 0.507 m in Zero_Bent_Knees)."""
    r, b, sim = _simulator(engine)
    try:
        p = sim.reset("standing_bent_knees")
        for _ in range(150):
            p = sim.step(np.zeros(len(r.joints)))
        assert p.head_pos[2] == pytest.approx(0.507, abs=0.01) and not p.sim_failed
    finally:
        sim.close()


def test_motor_torque_cap_is_ten_newton_metres(engine):
    """A joint commanded far beyond reach accelerates at (at most) 10 N*m over its inertia."""
    r, b = _backend(engine, drag="off")
    try:
        idx = r.joint_names.index("hj1")  # head yaw: neck + head turning about the vertical
        q = np.zeros(len(r.joints))
        q[idx] = r.joint["hj1"].lower + 0.01  # room to accelerate for a whole cycle before the stop
        _place_in_air(b, q)
        speeds = np.zeros(len(r.joints))
        speeds[idx] = 1000.0
        b.set_joint_speeds(speeds)
        b.step_cycle()
        inertia = r.body["neck"].inertia[2] + r.body["head"].inertia[2]
        assert b.state().qd[idx] == pytest.approx(10.0 * 0.02 / inertia, rel=0.1)
    finally:
        b.close()


def test_the_speed_clamp_and_the_one_cycle_delay(engine):
    r, b, sim = _simulator(engine)
    try:
        before = sim.reset("standing_zero").q
        idx = r.joint_names.index("laj1")  # shoulder pitch: moves freely standing
        cmd = np.zeros(len(r.joints))
        cmd[idx] = 20.0  # far above the 6.1395 rad/s cap
        q = [sim.step(cmd).q[idx] for _ in range(8)]
        limit = math.degrees(6.1395)
        assert abs(q[0] - before[idx]) < 0.05  # the command is still in flight
        assert (q[-1] - q[1]) / (6 * 0.02) == pytest.approx(limit, rel=0.012)
    finally:
        sim.close()


def test_saved_state_restores_exactly(engine):
    r, b = _backend(engine)
    try:
        b.place(StartState((0, 0, 0.386), (0, 0, 0, 1), (0.0,) * len(r.joints)))
        b.step_cycle()
        handle = b.save()
        runs = []
        for _ in range(2):
            b.restore(handle)
            speeds = np.linspace(-1, 1, len(r.joints))
            for _ in range(20):
                b.set_joint_speeds(speeds)
                b.step_cycle()
            runs.append(b.state().q.copy())
        assert np.array_equal(runs[0], runs[1])
    finally:
        b.close()


def test_the_same_seed_gives_the_same_episode(engine):
    from nao_lab.envs.nao_env import NaoEnv

    env = NaoEnv(sim=preset("sim", PRESETS[engine]), server=ServerSettings(noise_command=0.05, beam_noise_xy=0.01),
                 start_pose="fall_back", action_mode="targets_all")
    try:
        runs = []
        for seed in (3, 3, 4):
            obs, _ = env.reset(seed=seed)
            target = obs[:len(env.robot.joints)] + 20.0
            for _ in range(25):
                obs, *_ = env.step(np.clip(target, env.action_space.low, env.action_space.high))
            runs.append(obs.copy())
        assert np.array_equal(runs[0], runs[1]) and not np.array_equal(runs[0], runs[2])
    finally:
        env.close()


def test_a_rolling_ball_slows_as_its_drag_says_and_is_touched_by_the_foot_it_meets(engine):
    """Rolling on the ground, the ball's speed decays and it stops; rolled at the robot's foot,
    the backend names the foot it touches."""
    r, b, sim = _simulator(engine, ball=True)
    try:
        p = sim.reset("standing_bent_knees")
        foot = p.box_pos[list(b.box_names).index("rfoot")]
        sim.place_ball((foot[0] + 0.3, foot[1], F.BALL_RADIUS))
        _throw(engine, b, (-1.5, 0.0, 0.0))
        touched = set()
        for _ in range(30):
            sim.step(np.zeros(len(r.joints)))
            touched |= set(sim.ball_contacts())
        assert "rfoot" in touched
        sim.place_ball((3.0, 3.0, F.BALL_RADIUS))
        _throw(engine, b, (2.0, 0.0, 0.0))
        pos, cycles = sim.roll_ball(0.01, 2000)
        assert 0.5 < pos[0] - 3.0 < 20.0 and cycles < 2000  # it rolled, then stopped
    finally:
        sim.close()


def _throw(engine, b, v):
    """Give the ball a velocity (rolling without slipping): engine by engine, tests only."""
    w = (0.0, v[0] / F.BALL_RADIUS, 0.0)
    if engine == "pybullet":
        import pybullet as pb

        pb.resetBaseVelocity(b._ball, list(v), list(w), physicsClientId=b._client)
    else:
        import mujoco

        b.data.qvel[b._ball_v:b._ball_v + 3] = v
        b.data.qvel[b._ball_v + 3:b._ball_v + 6] = w
        mujoco.mj_forward(b.model, b.data)
    b._state = None


def test_the_tasks_run_unchanged_on_every_engine(engine):
    """An FC Portugal-free check: the committed get-up played on the engine, as the CLI does."""
    from nao_lab.behaviours import xml_io
    from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
    from nao_lab.tasks.getup import GetUpSettings
    from tests.conftest import ROOT

    behaviour = xml_io.load(ROOT / "experiments" / "getup" / "best_getup_a.xml")
    ev = SerialEvaluator(WorldSpec(0, preset("sim", PRESETS[engine]), RefereeSettings(), ServerSettings(),
                                   GetUpSettings()))
    try:
        out = ev.task.run(behaviour, seed=0)
    finally:
        ev.close()
    assert not out.sim_failed and math.isfinite(out.fitness) and out.final_height > 0.3


def test_a_rolling_balls_speed_decays_as_the_servers(engine):
    """The server's traces: a rolling ball's speed decays with a time constant of 0.94 s (its drag,
    -0.01 v and -5e-5 omega; analytically 0.95 s for a ball rolling without slipping)."""
    from nao_lab.fidelity import ball_decay_time

    r, b = _backend(engine, ball=True)
    try:
        b.place_ball((3.0, 3.0, F.BALL_RADIUS))
        _throw(engine, b, (3.0, 0.0, 0.0))
        track = []
        for _ in range(150):
            b.step_cycle()
            track.append(b.state().ball_pos.copy())
    finally:
        b.close()
    assert ball_decay_time(np.array(track)) == pytest.approx(0.94, abs=0.03)


@pytest.mark.parametrize("pose", ["lying_face_up", "lying_face_down", "fall_back", "fall_forward"])
def test_lying_and_fallen_start_poses(engine, pose):
    r, b, sim = _simulator(engine)
    try:
        p = sim.reset(pose)
    finally:
        sim.close()
    assert p.head_pos[2] < 0.1
    # at rest the accelerometer reads gravity: along the torso's y (forward) axis when on the back
    assert np.linalg.norm(p.acc) == pytest.approx(9.81, abs=0.5)
    assert p.acc[1] > 8 if pose in ("lying_face_up", "fall_back") else p.acc[1] < -8


def test_fall_back_travels_like_the_server(engine):
    """On the server the back fall moves the head 0.58 m back and leaves it at 0.064 m."""
    r, b, sim = _simulator(engine)
    try:
        p = sim.reset("fall_back")
    finally:
        sim.close()
    assert p.head_pos[0] == pytest.approx(-0.58, abs=0.06)
    assert p.head_pos[2] == pytest.approx(0.064, abs=0.005)


def test_sensors_standing_still(engine):
    # pybullet with plain motors: its faithful preset's creep-free motors (hold_gain 0.1) keep a robot
    # standing in the bent-knee stance jittering (gyro up to ~16 deg/s, accelerometer +-1 m/s^2), a
    # known shortcoming of that preset (README), which would hide the sensor conventions here
    r, b = _backend(engine, **({"hold_gain": 0.0} if engine == "pybullet" else {}))
    sim = Simulator(r, b, RefereeSettings(penalty="record"), ServerSettings())
    target = np.radians(sim.reset("standing_bent_knees").q)
    for _ in range(50):
        p = sim.step_targets(target)
    frp = p.frp
    stale = sim.step_targets(target)
    sim.step_targets(target)
    with pytest.raises(RuntimeError, match="before the next step"):
        stale.frp  # contacts are read on demand; an old perception says so instead of lying
    sim.close()
    assert p.acc == pytest.approx([0, 0, 9.81], abs=0.3)
    assert np.abs(p.gyro).max() < 2.0
    assert set(frp) == {"lfoot", "rfoot"}
    assert sum(f[2] for _, f in frp.values()) == pytest.approx(4.6071 * 9.81, rel=0.1)
    assert p.head_pos[2] == pytest.approx(0.507, abs=0.01)  # the server: 0.507 in ZBK


def test_a_standing_robot_rests_a_little_into_the_ground(engine):
    """The lowest contact point of a robot standing still: at or below the ground by the
    contacts' resting depth (the server's: about 1 mm, its surface layer; pybullet's: less), never deep."""
    r, b, sim = _simulator(engine)
    try:
        sim.reset("standing_zero")
        for _ in range(50):
            p = sim.step(np.zeros(len(r.joints)))
        lowest = p.raw.min_ground_z
    finally:
        sim.close()
    assert -0.005 < lowest <= 0.0
    if engine == "mujoco":  # the server's law: its 1 mm surface layer, plus what the contacts' softness adds
        assert -0.002 < lowest < -0.0009


def test_mujocos_robot_ground_contact_is_its_settings():
    """``sim.ground_robot_*`` are the robot-ground pair's rows: by default the server's mix of the
    robot's and the field's surfaces; a softer normal row (CFM x100) rests deeper, by about what
    ODE's law gives (CFM f h / ERP: some 3 mm at a standing foot corner's 6 N)."""
    s = preset("sim", "mujoco")
    assert (s.ground_robot_erp, s.ground_robot_cfm, s.ground_robot_slip) == F.mix_surfaces(F.SURFACE_ROBOT, F.SURFACE_FIELD)
    lowest = {}
    for cfm in (s.ground_robot_cfm, 100 * s.ground_robot_cfm):
        r, b = _backend("mujoco", ground_robot_cfm=cfm)
        sim = Simulator(r, b, RefereeSettings(penalty="off"), ServerSettings())
        try:
            sim.reset("standing_zero")
            for _ in range(50):
                p = sim.step(np.zeros(len(r.joints)))
            lowest[cfm] = p.raw.min_ground_z
        finally:
            sim.close()
    soft, stiff = lowest[100 * s.ground_robot_cfm], lowest[s.ground_robot_cfm]
    assert -0.006 < soft < stiff - 0.0015


@pytest.mark.parametrize("pose", ["fall_back_zero", "fall_forward_zero"])
def test_after_the_fall_fc_portugals_get_up_state_zero_brings_its_zero_pose(engine, pose):
    """FC Portugal's Get_Up state 0 (task.start=fall_zero): lying after the fall, the joints move
    from Fall_Back / Fall_Front to Zero (a joint the ground pins may stop short, as the state's
    100-cycle limit allows) and the body is calm."""
    from nao_lab.sim.poses import READY_CALM_GYRO, named_joint_angles

    r, b, sim = _simulator(engine)
    try:
        p = sim.reset(pose)
        q, gyro, head = p.q.copy(), p.gyro.copy(), p.head_pos[2]
        fallen = sim.reset(pose.removesuffix("_zero")).q.copy()
    finally:
        sim.close()
    zero = np.degrees(named_joint_angles(r, "fcp_zero"))
    assert np.abs(fallen - zero).max() > 10  # the fall's own pose is not Zero
    assert np.abs(q - zero).max() < 2.0 and np.abs(gyro).max() < READY_CALM_GYRO and head < 0.1


def test_a_ball_placed_moving_slides_then_rolls_and_a_dropped_one_bounces(engine):
    """The trainer's ball: placed at 2 m/s without spin, it moves at once and friction turns its
    sliding into rolling (a solid sphere keeps 5/7 of its speed) and drag slows it; dropped from 0.5 m it bounces
    (restitution 0.8 above 0.8 m/s) and comes to rest. How high is fidelity's business (make
    fidelity: the server's first apex is 0.249 m; MuJoCo's test in tests/test_fidelity.py)."""
    r, b, sim = _simulator(engine, ball=True)
    try:
        sim.reset("standing_bent_knees")
        sim.place_ball((3.0, 6.0, F.BALL_RADIUS), (2.0, 0.0, 0.0))
        x = [sim.step(None).ball_pos.copy() for _ in range(10)]
        speeds = np.linalg.norm(np.diff(np.array(x)[:, :2], axis=0), axis=1) / sim.cycle
        assert x[0][0] - 3.0 > 0.02  # moving from the first cycle
        assert speeds[1] == pytest.approx(1.395, rel=0.05)  # the server's (r0_ball_contact: 5/7 of 2, less drag)
        sim.place_ball((3.0, 6.0, 0.5 + F.BALL_RADIUS))
        z = np.array([sim.step(None).ball_pos[2] for _ in range(300)])
    finally:
        sim.close()
    first = int(np.argmin(z[:40]))
    apex = z[first:first + 40].max()
    assert 0.15 < apex < 0.5 and z[-1] == pytest.approx(F.BALL_RADIUS, abs=0.003)


def test_the_mujoco_kernels_compute_what_their_numpy_references_do():
    """``MujocoBackend``'s compiled contact rows and body velocities against the readable numpy
    versions, on states with robot-ground, ball-ground and ball-robot contacts (the ball bouncing
    in at speed)."""
    import mujoco

    r, b, sim = _simulator("mujoco", ball=True)
    try:
        p = sim.reset("standing_bent_knees")
        foot = p.box_pos[list(b.box_names).index("rfoot")]
        sim.place_ball((foot[0] + 0.12, foot[1], F.BALL_RADIUS + 0.002), (-3.0, 0.0, -1.5))
        checked = 0
        for _ in range(8):
            sim.step(np.zeros(len(r.joints)))
            d = b.data
            mujoco.mj_step1(b.model, d)
            n, k = d.nefc, d.ncon
            before = (d.efc_aref[:n].copy(), d.efc_R[:n].copy(), d.efc_D[:n].copy(), d.contact.mu[:k].copy())
            b._ode_contacts(1.0 / b.model.opt.timestep)
            fast = (d.efc_aref[:n].copy(), d.efc_R[:n].copy(), d.efc_D[:n].copy(), d.contact.mu[:k].copy())
            d.efc_aref[:n], d.efc_R[:n], d.efc_D[:n], d.contact.mu[:k] = before
            _ode_contacts_reference(b, 1.0 / b.model.opt.timestep)
            slow = (d.efc_aref[:n], d.efc_R[:n], d.efc_D[:n], d.contact.mu[:k])
            for a, c in zip(fast, slow):
                np.testing.assert_allclose(a, c, rtol=1e-12, atol=1e-12)
            b._vel = None
            for a, c in zip(b._velocities(), _velocities_reference(b)):
                assert np.array_equal(a, c)  # bit for bit: the same operations in the same order
            checked += k
    finally:
        sim.close()
    assert checked > 8  # contacts were there to compare


def test_mujocos_motor_rows_are_the_first_rows_in_every_state():
    """The backend sets the motors' references on rows 0..J-1 without looking them up each substep:
    MuJoCo puts dof friction first, in dof order, whatever contacts come after."""
    import mujoco

    r, b, sim = _simulator("mujoco", ball=True)
    friction = int(mujoco.mjtConstraint.mjCNSTR_FRICTION_DOF)
    try:
        for pose in ("standing_bent_knees", "fall_back", "fall_forward"):
            sim.reset(pose)
            for _ in range(5):
                sim.step(np.full(len(r.joints), 1.0))
                mujoco.mj_step1(b.model, b.data)  # the rows as the next step lays them out
                n = len(r.joints)
                assert (b.data.efc_type[:n] == friction).all() and b.data.nefc > n  # contacts follow
                assert np.array_equal(b.data.efc_id[:n], b._motor_dofs)
    finally:
        sim.close()


def test_the_roll_out_world_rolls_the_ball_as_the_robots_world_does(engine):
    """``roll_ball`` continues the ball in a world of its own (the kick's roll-out): the same
    contact law and drag, so it stops where the full world's ball stops."""
    r, b = _backend(engine, ball=True)
    try:
        b.place_ball((3.0, 6.0, F.BALL_RADIUS), (3.0, 0.0, 0.0))
        pos, cycles = b.roll_ball(0.01, 2000)
        b.place_ball((3.0, 6.0, F.BALL_RADIUS), (3.0, 0.0, 0.0))
        for _ in range(cycles):
            b.step_cycle()
        full = b.state().ball_pos
    finally:
        b.close()
    assert 1.0 < pos[0] - 3.0 and np.linalg.norm(pos[:2] - full[:2]) < 0.005
