"""What recorders receive: every cycle of a task's episode, roll-out cycles marked, all body
poses (the engine's own where it reports them), the slot, targets and the outcome, in records
a recorder may keep."""

from __future__ import annotations

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.config import preset
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.recorders.records import quaternions
from nao_lab.robot.kinematics import axis_angle
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.getup import GetUpSettings
from nao_lab.tasks.kick import KickSettings
from tests.conftest import ROOT


class Keep:
    def __init__(self) -> None:
        self.events: list[tuple[str, object]] = []

    def on_reset(self, r):
        self.events.append(("reset", r))

    def after_step(self, r):
        self.events.append(("step", r))

    def on_episode_end(self, r):
        self.events.append(("end", r))


def _run(task, xml: str, engine: str = "pybullet_fast", seed: int = 0):
    ev = SerialEvaluator(WorldSpec(0, preset("sim", engine), RefereeSettings(), ServerSettings(), task))
    keep = Keep()
    try:
        ev.task.env.hooks.subscribe(keep)
        outcome = ev.task.run(xml_io.load(ROOT / xml), seed=seed)
        names = ev.task.env.sim.box_names
    finally:
        ev.close()
    return keep.events, outcome, names


def test_a_kick_is_seen_cycle_by_cycle_to_its_ball_rolling_on():
    events, outcome, _ = _run(KickSettings(), "experiments/kick/best_kick_pybullet.xml")
    kinds = [k for k, _ in events]
    assert kinds[0] == "reset" and kinds[-1] == "end" and kinds.count("reset") == kinds.count("end") == 1
    steps = [r for k, r in events if k == "step"]
    assert [r.cycle for r in steps] == list(range(1, len(steps) + 1))  # one record per cycle, none missing
    assert [r.time for r in steps[:2]] == pytest.approx([0.02, 0.04])
    rolled = [r for r in steps if r.rollout]
    assert rolled and all(r.rollout for r in steps[steps.index(rolled[0]):])  # the roll-out ends the episode
    assert len(steps) == outcome.cycles + round(KickSettings().settle_time / 0.02)
    # the ball moves in the roll-out records; the robot is held as it was
    assert np.linalg.norm(rolled[-1].ball_pos[:2] - rolled[0].ball_pos[:2]) > 0.1
    assert rolled[-1].body_pos is rolled[0].body_pos
    # slots: none while settling, then 0, 1, ... in order, then none
    slots = [r.slot for r in steps]
    played = [s for i, s in enumerate(slots) if s >= 0 and (i == 0 or slots[i - 1] != s)]
    assert slots[0] == -1 and played == list(range(len(played))) and len(played) >= 2 and slots[-1] == -1
    end = events[-1][1]
    # the end carries the outcome: its dx is the ball's travel the records show (the robot faces +x)
    assert end.reward_terms["dx"] == pytest.approx(end.ball_pos[0] - steps[0].ball_pos[0], abs=0.02)
    assert end.reward_terms["cycles"] == len(steps) - round(KickSettings().settle_time / 0.02)
    # the episode places the ball at its reset: the reset's record has it at rest where the first step finds it
    assert events[0][1].ball_pos == pytest.approx(steps[0].ball_pos, abs=1e-3)
    assert end.ball_pos[0] - steps[0].ball_pos[0] == pytest.approx(outcome.dx, abs=0.02)  # facing +x


@pytest.mark.parametrize("engine", ["pybullet", "mujoco"])
def test_records_hold_every_body_as_the_engine_has_it(engine):
    """All bodies (not only the referee's boxes) with the targets commanded; the colliders'
    poses agree with the engine's own (MuJoCo's geom poses: a check of the kinematic chain)."""
    from nao_lab.envs.nao_env import NaoEnv

    env = NaoEnv(sim=preset("sim", engine), start_pose="standing_bent_knees", action_mode="targets_all")
    keep = Keep()
    env.hooks.subscribe(keep)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    boxes = []
    for _ in range(5):
        env.step(rng.uniform(env.action_space.low, env.action_space.high))
        boxes.append((env.sim.last.box_pos.copy(), env.sim.last.box_rot.copy()))
    names = env._maker.body_names if env._maker else ()
    box_names = env.sim.box_names
    env.close()
    steps = [r for k, r in keep.events if k == "step"]
    assert len(names) == len(env.robot.bodies) > len(box_names)
    for r, (pos, rot) in zip(steps, boxes):
        idx = [names.index(n) for n in box_names]
        assert r.body_pos.shape == (len(names), 3)
        np.testing.assert_allclose(r.body_pos[idx], pos, atol=1e-6)
        np.testing.assert_allclose(r.body_rot[idx], rot, atol=1e-9)
        assert r.targets is not None and r.targets.shape == r.q.shape
    # copies: a kept record does not change when the simulator steps on
    assert not np.allclose(steps[0].body_pos, steps[-1].body_pos)
    assert steps[0].q is not steps[1].q


def _sign(q: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """q and -q are one rotation."""
    return np.where((q * ref).sum(1, keepdims=True) < 0, -q, q)


def test_a_getup_episode_carries_its_slots_and_its_outcome():
    events, outcome, _ = _run(GetUpSettings(timeout=3.0), "experiments/getup/best_getup_a.xml", engine="pybullet")
    steps = [r for k, r in events if k == "step"]
    assert len(steps) == outcome.cycles and not any(r.rollout for r in steps)
    assert steps[0].slot == 0 and steps[-1].slot == -1
    # the end carries the outcome: stood, as the last half second of head heights shows (stand_hold)
    held = all(r.head_height >= 0.52 for r in steps[-25:])
    assert held and events[-1][1].reward_terms["stood"] == 1.0  # the engine it was made on: it stands
    assert events[-1][1].reward_terms["cycles"] == len(steps)


def test_quaternions_of_rotations():
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(50, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(-np.pi, np.pi, 50)
    rots = np.array([axis_angle(a, t) for a, t in zip(axes, angles)])
    want = np.column_stack([axes * np.sin(angles / 2)[:, None], np.cos(angles / 2)])
    np.testing.assert_allclose(_sign(quaternions(rots), want), want, atol=1e-9)
