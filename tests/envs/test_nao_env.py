"""The Gymnasium environment: API checks, seeded replay, bad actions, failed simulations."""

from __future__ import annotations

import json
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import nao_lab.envs  # noqa: F401  (registers NaoLab/Nao-v0)
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.sim.simulator import ServerSettings

ROLLOUT = """
import json, sys, numpy as np
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.sim.simulator import ServerSettings
env = NaoEnv(start_pose=sys.argv[1], server=ServerSettings(beam_noise_xy=0.02, noise_gyro=1.0))
obs, _ = env.reset(seed=7)
rng = np.random.default_rng(3)
out = [obs.tolist()]
for _ in range(40):
    obs, *_ = env.step(rng.uniform(env.action_space.low, env.action_space.high))
    out.append(obs.tolist())
print(json.dumps(out))
"""


def _rollout_here(pose: str) -> np.ndarray:
    env = NaoEnv(start_pose=pose, server=ServerSettings(beam_noise_xy=0.02, noise_gyro=1.0))
    obs, _ = env.reset(seed=7)
    rng = np.random.default_rng(3)
    out = [obs]
    for _ in range(40):
        obs, *_ = env.step(rng.uniform(env.action_space.low, env.action_space.high))
        out.append(obs)
    env.close()
    return np.array(out)


def test_passes_the_gymnasium_checker():
    env = gym.make("NaoLab/Nao-v0")
    check_env(env.unwrapped, skip_render_check=True)
    assert env.unwrapped.max_cycles == 500  # 10 s: the environment truncates itself
    env.close()


def test_truncation_is_the_environments_own_and_ends_the_episode_on_its_step():
    """gym.make's id truncates after max_cycles steps: the truncating step says so, and the
    recorders see the episode end on that step, not at the next reset."""
    events = []

    class Ends:
        def on_reset(self, r):
            events.append("reset")

        def after_step(self, r):
            events.append(r.cycle)

        def on_episode_end(self, r):
            events.append("end")

    env = gym.make("NaoLab/Nao-v0", max_cycles=3, sim="pybullet_fast")
    env.unwrapped.hooks.subscribe(Ends())
    env.reset(seed=0)
    flags = [env.step(env.action_space.sample())[3] for _ in range(3)]
    assert flags == [False, False, True] and events == ["reset", 1, 2, 3, "end"]
    env.reset(seed=1)  # nothing left open: no second end
    env.close()
    assert events == ["reset", 1, 2, 3, "end", "reset", "end"]
    with pytest.raises(ValueError, match="max_cycles=0"):
        NaoEnv(max_cycles=0)


@pytest.mark.parametrize("mode, size", [("targets", 20), ("targets_all", 22), ("speeds", 22)])
def test_action_modes(mode, size):
    env = NaoEnv(action_mode=mode)
    assert env.action_space.shape == (size,)
    env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert obs.shape == (28,) and env.observation_space.contains(obs)
    assert reward == 0.0 and not terminated and info["sim_time"] == pytest.approx(0.02)
    env.close()


def test_same_seed_same_trajectory_in_one_process_and_across_processes():
    a = _rollout_here("standing_zero")
    b = _rollout_here("standing_zero")
    assert np.array_equal(a, b)
    out = subprocess.run([sys.executable, "-c", ROLLOUT, "standing_zero"], capture_output=True, text=True, check=True)
    c = np.array(json.loads(out.stdout.strip().splitlines()[-1]), dtype=np.float32)
    assert np.array_equal(a, c)


def test_reset_after_an_episode_replays_the_first():
    env = NaoEnv(start_pose="fall_back")
    runs = []
    for _ in range(3):
        obs, _ = env.reset(seed=1)
        rows = [obs]
        for k in range(30):
            rows.append(env.step(np.full(20, 10.0 * np.sin(k)).clip(env.action_space.low, env.action_space.high))[0])
        runs.append(np.array(rows))
    env.close()
    assert np.array_equal(runs[0], runs[1]) and np.array_equal(runs[1], runs[2])


def test_nan_action_is_refused_naming_the_joint():
    env = NaoEnv()
    env.reset(seed=0)
    action = np.zeros(20)
    action[6] = np.nan  # lleg4 / llj4
    with pytest.raises(ValueError, match="llj4"):
        env.step(action)
    action[6] = np.inf
    with pytest.raises(ValueError, match="finite"):
        env.step(action)
    env.close()


def test_out_of_range_targets_are_clipped():
    env = NaoEnv(start_pose="standing_zero")
    env.reset(seed=0)
    big = np.full(20, 1000.0)
    for _ in range(60):
        obs, *_ = env.step(big)
    env.close()
    knee = env.robot.joint_names.index("llj4")
    assert obs[knee] <= np.degrees(env.robot.joint["llj4"].upper) + 2


def test_a_blown_up_simulation_ends_the_episode_without_crashing():
    env = NaoEnv(server=ServerSettings(blowup_speed=0.05))  # any swing counts as blown up
    env.reset(seed=0)
    for _ in range(50):
        obs, _, terminated, _, info = env.step(env.action_space.high)
        if terminated:
            break
    env.close()
    assert terminated and info["sim_failed"]
    assert np.all(np.isfinite(obs))


def test_info_reports_fouls_and_frozen_joints():
    from tests.sim.test_referee import LEGS_CROSSED

    env = NaoEnv(start_pose="lying_face_up")
    env.reset(seed=0)
    action = np.array([LEGS_CROSSED.get(n, 0.0) for n in env.action_joints])
    action[[env.action_joints.index(n) for n in ("laj1", "raj1")]] = -90
    seen = []
    for _ in range(25):
        _, _, _, _, info = env.step(action)
        seen += info["new_fouls"]
    env.close()
    assert info["fouls"] == len(seen) > 0
    assert "llj4" in info["frozen_joints"]


def test_recorders_see_each_episode_from_its_reset_to_one_end():
    """The first reset builds the fall (a real one, about 2 s of cycles): no recorder sees those
    cycles; on_reset comes first, then one after_step per step the agent takes, then one
    on_episode_end whatever ends the episode (here: the next reset, then close)."""
    events = []

    class Counting:
        def on_reset(self, p):
            events.append(("reset", p.time))

        def after_step(self, p):
            events.append(("step", p.time))

        def on_episode_end(self, p):
            events.append(("end", p.time))

    env = NaoEnv(start_pose="fall_back")
    env.hooks.subscribe(Counting())
    env.reset(seed=0)
    for _ in range(3):
        env.step(env.action_space.sample())
    env.reset(seed=1)  # the snapshot now: no building either
    env.close()
    assert [e for e, _ in events] == ["reset", "step", "step", "step", "end", "reset", "end"]
    assert [t for _, t in events[1:5]] == pytest.approx([0.02, 0.04, 0.06, 0.06])


def test_a_tasks_own_loop_ends_its_episode_once():
    """The get-up's loop stops on a stand, a still robot or the timeout, not through a terminated
    step: the episode still ends exactly once, when the loop does."""
    from nao_lab.behaviours import xml_io
    from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
    from nao_lab.config import preset
    from nao_lab.sim.referee import RefereeSettings
    from nao_lab.tasks.getup import GetUpSettings
    from tests.conftest import ROOT

    ends = []

    class Ends:
        def on_reset(self, p):
            ends.append("reset")

        def after_step(self, p):
            pass

        def on_episode_end(self, p):
            ends.append("end")

    ev = SerialEvaluator(WorldSpec(0, preset("sim", "pybullet_fast"), RefereeSettings(), ServerSettings(),
                                   GetUpSettings(timeout=1.5)))
    try:
        ev.task.env.hooks.subscribe(Ends())
        behaviour = xml_io.load(ROOT / "experiments" / "getup" / "best_getup_a.xml")
        for seed in (0, 1):
            ev.task.run(behaviour, seed=seed)
            assert ends[-1] == "end"
    finally:
        ev.close()
    assert ends == ["reset", "end", "reset", "end"]
