"""``sim=ensemble``: several NAO engines as one, each trial on the member its seed draws."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from nao_lab.config import preset
from nao_lab.errors import NaoLabError
from nao_lab.robot import build_robot
from nao_lab.sim.engines import make_simulator
from nao_lab.sim.mujoco_backend import MujocoBackend
from nao_lab.sim.pybullet_backend import PybulletBackend
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings

ROBOT = build_robot(0)


def _ensemble(server=ServerSettings(), **changes):
    return make_simulator(ROBOT, replace(preset("sim", "ensemble"), **changes), RefereeSettings(penalty="record"), server)


def _episode(sim, seed):
    p = sim.reset("fall_back", None if seed is None else np.random.default_rng(seed))
    target = p.raw.q + 0.3
    return type(sim.current.backend), np.array([sim.step_targets(target).head_pos[2] for _ in range(30)])


def test_each_trial_plays_on_the_member_its_seed_draws_and_the_same_seed_the_same_episode():
    sim = _ensemble()
    try:
        played = {seed: _episode(sim, seed) for seed in range(8)}
        kinds = [k for k, _ in played.values()]
        assert set(kinds) == {MujocoBackend, PybulletBackend}  # both members play, drawn by the seed
        for seed in (0, 1):
            kind, heads = _episode(sim, seed)
            assert kind is played[seed][0] and np.array_equal(heads, played[seed][1])
        mujoco = [h for k, h in played.values() if k is MujocoBackend][0]
        bullet = [h for k, h in played.values() if k is PybulletBackend][0]
        assert not np.allclose(mujoco, bullet)  # two engines, two worlds
        assert _episode(sim, None)[0] is MujocoBackend  # a noiseless trial plays on the first member
        assert sim.cycle == 0.02 and sim.box_names == sim.members[1].box_names  # the member's face
    finally:
        sim.close()


def test_a_member_that_is_not_a_nao_engine_or_named_twice_is_refused_in_one_line():
    with pytest.raises(NaoLabError, match="sim.members names 'simspark', not a NAO engine with a backend"):
        _ensemble(members=("mujoco", "simspark"))
    with pytest.raises(ValueError, match=r"sim.members=\['mujoco', 'mujoco'\] must name one engine or more, each once"):
        replace(preset("sim", "ensemble"), members=("mujoco", "mujoco"))


def test_the_worlds_noise_must_be_one_every_member_can_play():
    with pytest.raises(NaoLabError, match="noise_softness > 0 on sim.engine=pybullet"):
        _ensemble(ServerSettings(noise_softness=0.5))
    sim = _ensemble(ServerSettings(noise_mass=0.05, noise_torque=0.1))
    sim.close()
