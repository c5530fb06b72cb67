"""The policies' environments: one definition of a stand and of a kick with the slot episodes,
rewards by ``reward=`` whose ``info`` terms sum to the reward, no degenerate optimum."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.neural import NeuralBehaviour, PolicyShape, make_networks
from nao_lab.tasks import PolicyRunner, policy_env
from nao_lab.behaviours.slots import PoseMove, SlotPlayer
from nao_lab.config import preset
from nao_lab.optimisers.evaluator import SerialEvaluator, WorldSpec
from nao_lab.rewards.getup import GetUpRewardSettings
from nao_lab.rewards.kick import KickRewardSettings
from nao_lab.sim.poses import named_joint_angles
from nao_lab.behaviours.reference import SlotTeacher
from nao_lab.tasks.getup import GetUpSettings, StandJudge
from nao_lab.tasks.kick import KickSettings
from tests.conftest import ROOT

FAST = preset("sim", "pybullet_fast")


def _spec(task, reward, sim=FAST, neural=True):
    return WorldSpec(0, sim, preset("referee", "penetration"), preset("server", "league"), task, reward, neural)


def _play(env, targets_of, seed=0, options=None):
    """An open-loop "policy": ``targets_of(env, k)`` -> the controlled joints' targets (deg)."""
    env.reset(seed=seed, options=options)
    steps = []
    for k in range(100000):
        obs, r, te, tr, info = env.step(targets_of(env, k))
        steps.append((r, info))
        if te or tr:
            return steps, te, tr
    raise AssertionError("no end")


def _slot_targets(behaviour, after_pose, after_move, hold_cycles=0, hold=None):
    """A slot behaviour's targets as a policy would send them: ``hold`` for ``hold_cycles``, the
    behaviour, then the move to ``after_pose`` (as the slot tasks do)."""
    state = {}

    def targets_of(env, k):
        if k == 0:
            state["after"] = PoseMove.for_robot(env.robot, np.degrees(named_joint_angles(env.robot, after_pose)),
                                                env.sim.cycle, after_move)
            state["player"] = None
        idx = [env.robot.joint_names.index(n) for n in env.action_joints]
        if k < hold_cycles:
            return hold[idx]
        if state["player"] is None:
            state["player"] = SlotPlayer(behaviour, env.robot, env.sim.cycle)
            state["player"].start(np.radians(env.sim.last.q))
        p = state["player"]
        full = np.degrees(p.targets()) if not p.done else state["after"].targets(env.sim.last.q, env.sim.in_flight_deg)
        return np.clip(full[idx], env.action_space.low, env.action_space.high)

    return targets_of


def test_the_stand_judge_needs_the_hold_upright_and_ends_a_still_robot():
    s = GetUpSettings(stand_hold=0.1, still_time=0.1)  # 5 cycles each
    j = StandJudge(s, 0.02)
    up, tilted = math.cos(math.radians(10)), math.cos(math.radians(40))
    assert not any(j.observe(k, 0.53, up) for k in range(1, 5))
    assert not j.observe(5, 0.53, tilted)  # tilted past 30 degrees: the run starts again
    assert [j.observe(k, 0.53, up) for k in range(6, 11)] == [False] * 4 + [True]
    assert j.stood_at == pytest.approx(6 * 0.02) and j.sway == pytest.approx(math.radians(10))
    j.reset()
    assert not j.observe(1, 0.51, up)  # below 0.54 - 0.02
    assert [j.lying_still(0.2) for _ in range(6)] == [False] * 5 + [True]  # the first cycle sets where it lies
    flying = StandJudge(GetUpSettings(stand_hold=0.1, standing_height=1.0, stand_ceiling=0.05), 0.02)
    assert not any(flying.observe(k, 1.06, up) for k in range(1, 8))  # above 1.0 + 0.05: in the air
    assert [flying.observe(k, 1.04, up) for k in range(8, 13)] == [False] * 4 + [True]  # landed: the hold counts from here
    assert flying.stood_at == pytest.approx(8 * 0.02)


def test_the_getup_environment_stands_where_the_slot_episode_stands():
    """One definition of "stood up": the committed get-up, played as a policy would play it,
    stands in the environment on the cycle the slot episode says."""
    path = ROOT / "experiments" / "getup" / "best_getup_a.xml"
    rec = xml_io.recorded(path)
    task = GetUpSettings(fall=rec.get("task.fall", "back"), after_pose=rec.get("task.after_pose", "zero"),
                         after_move=rec.get("task.after_move", "harmonised"))
    sim = preset("sim", "pybullet")
    slot = SerialEvaluator(_spec(task, GetUpRewardSettings(), sim, neural=False))
    behaviour = xml_io.load(path, slot.task.env.robot)
    expected = slot.task.run(behaviour, seed=3)
    slot.close()
    assert expected.stood
    reward = GetUpRewardSettings(name="getup_height", stand_to_timeout=True)
    env = policy_env(_spec(replace(task, observe_time=True), reward, sim))
    teacher = SlotTeacher(behaviour, task.after_pose, task.after_move)  # the imitation's teacher (optimiser.teachers)

    def targets_of(e, k):
        if k == 0:
            teacher.start(e)
        return teacher.targets(e)

    steps, terminated, truncated = _play(env, targets_of, seed=3)
    got = env.task.outcome
    env.close()
    assert terminated and not truncated and got.stood
    assert got.dt == pytest.approx(expected.dt, abs=0.021)  # within a cycle (the env holds the head at 0)
    heights = [info["head_height"] for _, info in steps]
    assert [info["reward_getup_height"] for _, info in steps] == pytest.approx([min(h, 0.54) / 0.54 for h in heights])
    # the stand that ends the episode pays standing's reward for the cycles left to the 10 s timeout
    rest = [info.get("reward_stand_to_timeout") for _, info in steps]
    assert rest[:-1] == [None] * (len(steps) - 1) and rest[-1] == pytest.approx(500 - len(steps))
    # a residual policy that outputs 0 plays its reference: the same stand on the same cycle
    shape = PolicyShape(env.observation_space.shape[0], env.action_space.shape[0], action_mode="residual",
                        references=((task.fall.value, path.read_text()),))
    _, actor, _ = make_networks(shape)
    for param in actor.parameters():
        param.data.zero_()
    zero = NeuralBehaviour(shape, {k: v.numpy() for k, v in actor.state_dict().items()}, "")
    env = policy_env(_spec(replace(task, observe_time=True), reward, sim))
    played = PolicyRunner(env).run(zero, seed=3)
    env.close()
    assert played.stood and played.dt == pytest.approx(got.dt, abs=1e-9) and played.fouls == got.fouls


@pytest.mark.parametrize("reward", ["getup_height", "getup_progress", "getup_progress_delta", "getup_discounted"])
def test_a_getup_episodes_reward_terms_are_worked_out_from_each_perception(reward):
    """Each cycle's terms, worked out by hand from what the robot is after the step (its head
    height, torso tilt, joint speeds, new fouls), and the reward is their sum."""
    r = GetUpRewardSettings(name=reward, upright_weight=0.1, joint_speed_weight=0.01)
    task = GetUpSettings(fall="front", timeout=1.0)
    env = policy_env(_spec(task, r))
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    best = float(env.sim.last.head_pos[2])
    for k in range(50):
        _, r_t, terminated, truncated, info = env.step(rng.uniform(env.action_space.low, env.action_space.high))
        p = env.sim.last
        h, share = float(p.head_pos[2]), min(0.54, float(p.head_pos[2])) / 0.54
        qd = np.radians(p.qd)
        want = {"upright": 0.1 * float(p.torso_rot[2, 2]), "joint_speed": -0.01 * float(qd @ qd) / len(qd)}
        if info["new_fouls"]:
            want["fouls"] = -task.foul_penalty * len(info["new_fouls"])
        if reward == "getup_height":
            want[reward] = share
        elif reward != "getup_discounted":  # progress: +1 for a new best head height, -1 otherwise (never standing here)
            d = abs(share - min(0.54, best) / 0.54) if reward == "getup_progress_delta" else 0.0
            want[reward] = 1.0 + d if h > best else -1.0 - d
        best = max(best, h)
        if truncated:  # the sparse reward and the end's penalties, on the last step
            o = env.task.outcome
            if reward == "getup_discounted":
                want[reward] = o.reward
            if o.airborne:
                want["airborne"] = -task.airborne_penalty * o.airborne
        got = {k[len("reward_"):]: v for k, v in info.items() if k.startswith("reward_")}
        assert got == pytest.approx(want, abs=1e-9), k
        assert r_t == pytest.approx(sum(want.values()), abs=1e-9)
        assert not terminated
    env.close()
    assert truncated and k == 49  # 1 s


def test_either_side_draws_both_falls_and_a_slot_behaviour_refuses_it():
    env = policy_env(_spec(GetUpSettings(fall="either", timeout=0.1), GetUpRewardSettings(name="getup_height")))
    ups = set()
    for seed in range(8):
        obs, _ = env.reset(seed=seed)
        n = len(env.robot.joints) + 6 + 1  # the "up" term: the world's up axis in the torso frame
        ups.add(float(np.sign(obs[n])))  # its forward component: + lying on the back, - on the front
    env.close()
    assert ups == {-1.0, 1.0}  # lying on its back and on its front
    from nao_lab import tasks

    with pytest.raises(ValueError, match="task.fall=either draws a side per episode"):
        tasks.check(GetUpSettings(fall="either"), GetUpRewardSettings(), None)
    with pytest.raises(ValueError, match="reward=getup_height is a per-step reward"):
        tasks.check(GetUpSettings(), GetUpRewardSettings(name="getup_height"), None)


def _kick_env(reward, sim=FAST, **task):
    return policy_env(_spec(KickSettings(**task), reward, sim))


def test_a_kick_toward_the_target_scores_above_doing_nothing():
    """No degenerate optimum: the untouched ball is scored when its episode ends (``touch_time``, or
    the timeout's truncation), and a real kick toward the target scores more; the kick is the slot
    kick's definition."""
    path = ROOT / "experiments" / "kick" / "best_kick_pybullet.xml"
    target = {"target": (4.0, 0.0)}
    env = _kick_env(KickRewardSettings(name="target_distance"), preset("sim", "pybullet"), name="targeted_kick",
                    timeout=4.0)  # the engine the committed kick was made on
    stance = np.degrees(named_joint_angles(env.robot, "bent_knees"))
    idx = [env.robot.joint_names.index(n) for n in env.action_joints]
    still, ended, _ = _play(env, lambda e, k: stance[idx], options=target)
    nothing = env.task.outcome
    assert ended and len(still) == 150 and nothing.touch_slot == 0  # task.touch_time: 3 s untouched
    assert still[-1][0] == pytest.approx(-nothing.error) and all(r == 0 for r, _ in still[:-1])
    assert nothing.error == pytest.approx(math.hypot(4.0 - 0.2, 0.108), abs=0.02)
    behaviour = xml_io.load(path, env.robot)
    kicked, terminated, _ = _play(env, _slot_targets(behaviour, "bent_knees", "direct", 25, stance), options=target)
    kick = env.task.outcome
    env.close()
    assert kick.touch_slot == 1 and kick.touched_by in ("rfoot", "lfoot") and kick.dx > 1.0
    assert sum(r for r, _ in kicked) > sum(r for r, _ in still)
    assert kicked[-1][0] == pytest.approx(-kick.error - 0.5 * kick.fell - kick.fouls)


def test_kick_shaping_terms_are_worked_out_from_the_ball_and_foot_and_the_untouched_ball_ends_the_episode():
    """The approach term is the kicking foot's step toward the ball this cycle (m), the progress
    term the ball's step forward (m), both from the positions after each step; the reward is
    their sum (and the end's score)."""
    r = KickRewardSettings(name="kick_sparse", approach_weight=2.0, progress_weight=3.0)
    env = _kick_env(r, touch_time=0.5)
    rng = np.random.default_rng(1)
    env.reset(seed=0)
    foot = env.sim.box_names.index("rfoot")

    def where(p):
        return float(np.linalg.norm(p.ball_pos - p.box_pos[foot])), float(p.ball_pos[0])  # the robot faces +x

    gap, x = where(env.sim.last)
    x0, seen_approach = x, False
    for k in range(100):
        _, r_t, terminated, truncated, info = env.step(rng.uniform(env.action_space.low, env.action_space.high))
        now_gap, now_x = where(env.sim.last)
        want = {"progress": 3.0 * (now_x - x)}
        touched = env.task.watch.touched
        if not touched:
            want["approach"] = 2.0 * (gap - now_gap)
            seen_approach = True
        if terminated or truncated:  # the score, once: eq. 6.4's dx, less a fall's and the fouls' penalties
            o = env.task.outcome
            want["kick_sparse"] = o.reward
            assert o.reward == pytest.approx(now_x - x0, abs=0.02)
            want.update({key: v for key, v in (("fall", -0.5 * o.fell), ("fouls", -1.0 * o.fouls)) if v})
        got = {key[len("reward_"):]: v for key, v in info.items() if key.startswith("reward_")}
        assert got == pytest.approx(want, abs=1e-6), k
        assert r_t == pytest.approx(sum(want.values()), abs=1e-6)
        gap, x = now_gap, now_x
        if terminated or truncated:
            break
    env.close()
    assert terminated and k < 25 and seen_approach  # 0.5 s untouched (or a fall)
    with pytest.raises(ValueError, match="kick_slot_gated gates on a behaviour's slots"):
        _kick_env(KickRewardSettings(name="kick_slot_gated"))


def test_a_policy_may_see_the_clock_and_start_crouching_or_sitting():
    """``task.observe_time``: the last observation term is the episode's time; ``task.extra_starts``
    with ``extra_share=1``: every episode starts from one of them (head at crouching's or sitting's
    height, torso upright), and a slot behaviour refuses them in one line."""
    from nao_lab.tasks import check
    from nao_lab.robot.model import build_robot

    task = GetUpSettings(fall="either", timeout=1.0, observe_time=True, extra_starts=("crouching", "sitting"),
                         extra_share=1.0)
    env = policy_env(_spec(task, GetUpRewardSettings(name="getup_height"), preset("sim", "mujoco")))
    heights = set()
    for seed in range(6):
        obs, _ = env.reset(seed=seed)
        assert obs[-1] == 0.0
        heights.add(round(env.sim.last.head_pos[2], 2))
        assert env.sim.last.torso_rot[2, 2] > math.cos(math.radians(20))
        for k in range(1, 4):
            obs, *_ = env.step(env.commanded)
            assert obs[-1] == pytest.approx(0.02 * k)
    env.close()
    assert len(heights) == 2 and min(heights) > 0.25 and max(heights) < 0.5  # both drawn, neither lying nor standing
    with pytest.raises(ValueError, match="task.extra_starts are a policy's"):
        check(replace(task, fall="back"), GetUpRewardSettings(), build_robot(0), False)


def _return_and_fitness(env, targets_of, seed):
    steps, _, _ = _play(env, targets_of, seed=seed)
    outcome = env.task.outcome
    env.close()
    return sum(r for r, _ in steps), outcome


def test_the_environments_return_is_the_slot_scores_fitness_whatever_the_weights():
    """Issue 26's drift: the environment's get-up return left out airborne_penalty (default 2.0),
    near_foul_penalty and sway_penalty, the kick's near_foul_penalty and sway_penalty, so PPO
    trained on another objective than CMA-ES's. Now both take the task's ``penalties``: with a
    sparse reward and no shaping the return is the fitness, and each weight moves both."""
    flail = np.random.default_rng(3)  # from the front, flailing: fouls, airborne cycles, near fouls

    def random_targets(e, k):
        return flail.uniform(e.action_space.low, e.action_space.high)

    base = GetUpSettings(fall="front", timeout=1.5, near_foul_depth=0.0)
    weights = [{}, {"foul_penalty": 0.3}, {"airborne_penalty": 5.0}, {"near_foul_penalty": 0.2}]
    seen = []
    for w in weights:
        flail = np.random.default_rng(3)
        ret, o = _return_and_fitness(policy_env(_spec(replace(base, **w), GetUpRewardSettings())), random_targets, 3)
        assert ret == pytest.approx(o.fitness, abs=1e-9)
        seen.append(o.fitness)
    assert o.fouls > 0 and o.airborne > 0 and o.deepest > 0  # each weight had something to weigh
    assert len(set(seen)) == len(seen)  # and each moved the fitness (and so the return)
    # a stand, for the sway: the committed get-up played as a policy would play it
    path = ROOT / "experiments" / "getup" / "best_getup_a.xml"
    rec = xml_io.recorded(path)
    task = GetUpSettings(fall=rec["task.fall"], after_pose=rec["task.after_pose"], after_move=rec["task.after_move"],
                         sway_penalty=3.0)
    sim = preset("sim", "pybullet")
    env = policy_env(_spec(task, GetUpRewardSettings(), sim))
    teacher = SlotTeacher(xml_io.load(path, env.robot), task.after_pose, task.after_move)

    def taught(e, k):
        if k == 0:
            teacher.start(e)
        return teacher.targets(e)

    ret, o = _return_and_fitness(env, taught, 3)
    assert o.stood and o.sway > 0 and ret == pytest.approx(o.fitness, abs=1e-9)
    # the kick: flailing, it falls and fouls; near fouls and sway weighed too
    kick = KickSettings(near_foul_penalty=0.1, sway_penalty=0.7, touch_time=1.5)
    flail = np.random.default_rng(5)
    ret, o = _return_and_fitness(policy_env(_spec(kick, KickRewardSettings("kick_sparse"))), random_targets, 5)
    assert o.sway > 0 and ret == pytest.approx(o.fitness, abs=1e-9)
