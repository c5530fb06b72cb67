"""The world's noise (``server.noise_mass`` ... ``noise_delay``, conf/noise/world.yaml): each trial's
physics drawn afresh and played by the engine, the world as built again for a trial without it, and
refused in one line where an engine cannot play it."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from nao_lab.config import preset, settings, typed
from nao_lab.errors import NaoLabError
from nao_lab.robot import build_robot
from nao_lab.sim.backend import NOMINAL, Physics
from nao_lab.sim.engines import check_noise, make_simulator
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import PHYSICS_KEYS, ServerSettings, draw_physics
from nao_lab.sim import mujoco_backend as MB

ROBOT = build_robot(0)
WORLD = ServerSettings(noise_mass=0.05, noise_torque=0.1, noise_friction=0.3, noise_softness=0.5, noise_delay=0.2)


@pytest.fixture(params=["mujoco", "pybullet"])
def engine(request):
    return request.param


def _sim(engine, server=ServerSettings()):
    return make_simulator(ROBOT, preset("sim", engine), RefereeSettings(penalty="record"), server)


def _hold(sim, cycles=40, physics=None, seed=None):
    """Stand in the bent-knee stance, targets held, for ``cycles``: the head's heights."""
    p = sim.reset("standing_bent_knees", None if seed is None else np.random.default_rng(seed))
    if physics is not None:
        sim._set_physics(physics, 0)
    target = p.raw.q.copy()
    return np.array([sim.step_targets(target).head_pos[2] for _ in range(cycles)])


def test_without_the_worlds_noise_nothing_is_drawn_and_the_world_is_as_built():
    rng, twin = np.random.default_rng(1), np.random.default_rng(1)
    physics, extra = draw_physics(ServerSettings(noise_command=0.05), rng, len(ROBOT.bodies), len(ROBOT.joints))
    assert physics.nominal and extra == 0
    assert rng.random() == twin.random()  # the other noises' draws stay where they were


def test_the_factors_are_log_normal_about_one_and_the_delay_as_often_as_asked():
    rng = np.random.default_rng(0)
    draws = [draw_physics(WORLD, rng, len(ROBOT.bodies), len(ROBOT.joints)) for _ in range(2000)]
    mass = np.log(np.concatenate([p.mass for p, _ in draws]))
    torque = np.log(np.concatenate([p.torque for p, _ in draws]))
    friction = np.log([p.friction for p, _ in draws])
    softness = np.log([p.softness for p, _ in draws])
    for logs, std in ((mass, 0.05), (torque, 0.1), (friction, 0.3), (softness, 0.5)):
        assert abs(logs.mean()) < 0.1 * std and logs.std() == pytest.approx(std, rel=0.08)
    assert np.mean([extra for _, extra in draws]) == pytest.approx(0.2, abs=0.03)
    assert draws[0][0].mass.shape == (len(ROBOT.bodies),) and draws[0][0].torque.shape == (len(ROBOT.joints),)


def test_weak_motors_let_a_standing_robot_sink_and_the_next_nominal_trial_is_the_first_again(engine):
    sim = _sim(engine)
    try:
        nominal = _hold(sim)
        weak = _hold(sim, physics=Physics(torque=np.full(len(ROBOT.joints), 0.05)))
        heavy = _hold(sim, physics=Physics(mass=np.full(len(ROBOT.bodies), 30.0)))
        again = _hold(sim)
        assert nominal[-1] - nominal[0] > -0.005  # the stance holds
        assert weak[-1] < nominal[-1] - 0.05 and heavy[-1] < nominal[-1] - 0.05  # 5 cm lower, falling
        assert np.array_equal(nominal, again)
    finally:
        sim.close()


def test_mujocos_ground_contact_is_the_perturbed_one():
    sim = _sim("mujoco")
    b = sim.backend
    try:
        built = b._pairs.copy()
        b.perturb(Physics(friction=2.0, softness=3.0))
        g, r = MB._FIELD, MB._ROBOT
        assert b._pairs[r, g, 1] == pytest.approx(3.0 * built[r, g, 1]) == pytest.approx(b._pairs[g, r, 1])
        assert b._pairs[r, g, 2] == pytest.approx(built[r, g, 2] / 2.0)
        assert np.array_equal(b._pairs[MB._BALL], built[MB._BALL])  # the ball's contacts are the fitted ones
        soft = _hold(sim, physics=Physics(softness=1e4))  # a ground 10,000 times softer: the robot sinks into it
        assert soft[-1] < _hold(sim)[-1] - 0.01
        b.perturb(NOMINAL)
        assert np.array_equal(b._pairs, built)
    finally:
        sim.close()


def test_an_extra_cycle_of_delay_acts_a_cycle_later():
    sim = _sim("mujoco")
    try:
        moved = []
        for extra in (0, 1):
            sim.reset("standing_bent_knees")
            sim._set_physics(NOMINAL, extra)
            q0 = sim.last.raw.q.copy()
            speeds = np.zeros(len(ROBOT.joints))
            speeds[ROBOT.joint_names.index("hj1")] = 2.0
            qs = [sim.step(speeds).raw.q[ROBOT.joint_names.index("hj1")] - q0[ROBOT.joint_names.index("hj1")]
                  for _ in range(3)]
            moved.append(np.abs(qs) > 0.01)
        assert list(moved[0]) == [False, True, True] and list(moved[1]) == [False, False, True]
        sim.reset("standing_bent_knees")
        assert sim.delay.delay == 1  # a trial without the noise has the server's delay again
    finally:
        sim.close()


def test_a_seeded_noisy_trial_is_the_same_world_each_time_and_another_seed_another(engine):
    sim = _sim(engine, WORLD if engine == "mujoco" else replace(WORLD, noise_softness=0.0))  # Bullet's contacts are rigid
    try:
        a, b, c = _hold(sim, seed=5), _hold(sim, seed=5), _hold(sim, seed=6)
        assert np.array_equal(a, b) and not np.array_equal(a, c)
    finally:
        sim.close()


def test_an_engine_that_cannot_play_a_noise_refuses_it_in_one_line(tmp_path):
    check_noise(preset("sim", "mujoco"), WORLD)  # every one
    with pytest.raises(NaoLabError, match=r"noise_softness > 0 on sim.engine=pybullet, which perturbs only"):
        check_noise(preset("sim", "pybullet"), WORLD)
    check_noise(preset("sim", "pybullet"), replace(WORLD, noise_softness=0.0))
    with pytest.raises(NaoLabError, match="sim.engine=simspark, which plays its own physics"):
        check_noise(preset("sim", "simspark"), replace(WORLD, **{k: 0.0 for k in PHYSICS_KEYS[1:]}))
    from tests.conftest import cli_run

    out = cli_run(["mode=evaluate", "sim=pybullet", "evaluate.noise_softness=0.5", "evaluate.trials=1",
                   "behaviour.file=experiments/getup/best_getup_a.xml", f"hydra.run.dir={tmp_path}"])
    text = out.stderr + out.stdout
    errors = [ln for ln in text.splitlines() if "[ERROR]" in ln]
    assert out.returncode == 2 and len(errors) == 1 and "noise_softness > 0 on sim.engine=pybullet" in errors[0]
    assert "Traceback" not in text


def test_a_search_under_the_worlds_noise_is_evaluated_in_the_world_as_built(compose):
    from nao_lab.worlds import build_parts, world_spec

    cfg = typed(compose("experiment=getup_mujoco_world", "behaviour.init_file=experiments/getup/best_getup_a.xml"))
    parts = build_parts(cfg)
    search, evaluation = world_spec(cfg, parts), world_spec(cfg, parts, evaluation=True)
    own = settings(cfg.evaluate)
    for k in PHYSICS_KEYS:
        assert getattr(search.server, k) > 0 and getattr(evaluation.server, k) == getattr(own, k) == 0.0
    assert math.isclose(search.server.noise_command, evaluation.server.noise_command)
