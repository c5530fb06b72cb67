"""PPO's warm starts and training worlds: behaviour cloning from slot get-ups (``optimiser.teachers``),
an earlier run's networks (``optimiser.init_policy``), the evaluation's noise in training
(``optimiser.noisy_training``)."""

from __future__ import annotations

import csv
from types import SimpleNamespace
from pathlib import Path

import numpy as np
import pytest
import torch

from tests.optimisers.test_ppo import SMALL, _run

ROOT = Path(__file__).resolve().parents[2]
BACK = "experiments/getup/run_mujoco_back_margin/result.xml"
FRONT = "experiments/getup/run_mujoco_front_margin/result.xml"


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_an_action_maps_onto_the_ranges_or_steps_from_the_last_targets_and_back():
    from nao_lab.behaviours.neural import ActionMap, PolicyShape

    low, high = np.array([-90.0, 0.0, -45.0]), np.array([1.0, 130.0, 45.0])
    previous = np.array([-80.0, 125.0, 0.0])
    env = SimpleNamespace(action_space=SimpleNamespace(low=low, high=high), commanded=previous)  # last targets
    absolute = ActionMap(PolicyShape(3, 3), env)
    delta = ActionMap(PolicyShape(3, 3, action_mode="delta", delta_max=10.0), env)
    targets = np.array([-30.0, 130.0, 0.0])
    assert absolute.action_of(targets) == pytest.approx([2 * 60 / 91 - 1, 1.0, 0.0])
    assert absolute.targets(absolute.action_of(targets)) == pytest.approx(targets)
    # a step of at most 10 deg from last cycle's, within the ranges: -80 - 10, 125 + 10 -> 130, 0 + 5
    assert delta.targets(np.array([-1.0, 1.0, 0.5])) == pytest.approx([-90.0, 130.0, 5.0])
    assert delta.action_of(np.array([-85.0, 130.0, 30.0])) == pytest.approx([-0.5, 0.5, 1.0])
    assert delta.targets(np.zeros(3)) == pytest.approx(previous)  # 0 holds


def test_a_residual_action_steps_from_its_reference_get_up_and_the_policy_file_carries_it(tmp_path):
    """``action_mode=residual``: each cycle's targets are the reference get-up's of the side the
    episode fell to, plus up to ``delta_max``; 0 plays the reference. The policy file carries the
    reference's text; an episode from no fall is refused in one line."""
    from dataclasses import replace

    from nao_lab.tasks import policy_env
    from nao_lab.behaviours.neural import ActionMap, NeuralBehaviour, PolicyShape, make_networks, \
        POLICY_FORMAT, policy_record
    from nao_lab.behaviours.reference import SlotTeacher
    from nao_lab.errors import NaoLabError
    from nao_lab.rewards.getup import GetUpRewardSettings
    from nao_lab.robot.model import build_robot
    from nao_lab.tasks.getup import GetUpSettings
    from tests.optimisers.test_ppo import _spec

    text = (ROOT / BACK).read_text()
    spec = _spec(GetUpSettings(fall="back", timeout=1.0), GetUpRewardSettings(name="getup_height"))
    env = policy_env(spec)
    shape = PolicyShape(env.observation_space.shape[0], env.action_space.shape[0], action_mode="residual",
                        delta_max=4.0, references=(("back", text),))
    actions, teacher = ActionMap(shape, env), SlotTeacher.from_xml(text, env.robot, BACK)
    low, high = env.action_space.low, env.action_space.high
    env.reset(seed=1)
    actions.start()
    teacher.start(env)
    for k in range(40):  # through the first slots: the reference's clock runs with the episode's
        reference = teacher.targets(env)
        assert actions.action_of(reference) == pytest.approx(np.zeros(len(reference)), abs=1e-9)
        a = np.full(len(reference), 0.5 if k % 2 else -1.0)
        sent = actions.targets(a)
        assert sent == pytest.approx(np.clip(reference + 4.0 * a, low, high))
        env.step(sent)
    env.close()
    _, actor, _ = make_networks(shape)
    path = tmp_path / "policy.pt"
    torch.save({"policy": policy_record(shape, actor, "", False)}, path)
    loaded = NeuralBehaviour.load(path)
    assert loaded.shape == shape and loaded.shape.references[0] == ("back", text)
    assert torch.load(path, weights_only=True)["policy"]["format"] == POLICY_FORMAT == 3  # plain data since format 3
    crouched = policy_env(replace(spec, task=replace(spec.task, extra_starts=("crouching",), extra_share=1.0)))
    crouched.reset(seed=0)
    with pytest.raises(NaoLabError, match="references get up from the back; this episode starts from no fall"):
        ActionMap(shape, crouched).start()
    crouched.close()


def test_a_run_clones_its_teachers_before_ppo_and_a_resume_does_not_clone_again(tmp_path):
    """Both sides' teachers demonstrate in the training world; the clone's errors fall epoch by
    epoch, it is evaluated at iteration 0 and checkpointed; a resume continues from PPO's
    checkpoints without cloning again."""
    run = tmp_path / "run"
    args = SMALL + [f"optimiser.teachers=[{BACK},{FRONT}]", "optimiser.teacher_episodes=1",
                    "optimiser.imitation_epochs=4", "optimiser.imitation_rounds=1", "optimiser.summary_trials=0",
                    "task.observe_time=true", "optimiser.observe_action=true"]
    r = _run(*args, "optimiser.total_frames=256", f"hydra.run.dir={run}", cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    rows = _rows(run / "imitation.csv")
    assert [(row["round"], row["epoch"]) for row in rows] == [(str(k), str(e)) for k in (0, 1) for e in range(1, 5)]
    assert int(rows[0]["episodes"]) == 2 and int(rows[-1]["episodes"]) == 4  # a teacher per side, each round
    assert float(rows[3]["actor_mse"]) < float(rows[0]["actor_mse"])
    assert int(rows[0]["samples"]) == 100  # two 1 s episodes of 50 cycles (task.timeout=1.0)
    assert [row["iteration"] for row in _rows(run / "evaluation.csv")][:2] == ["0", "2"]
    before = (run / "imitation.csv").read_text()
    r = _run(f"resume={run}", "optimiser.total_frames=512", cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    assert (run / "imitation.csv").read_text() == before and "imitation round" not in r.stderr + r.stdout
    assert torch.load(run / "checkpoint.pt", weights_only=True)["frames"] == 512


def test_the_teachers_refusals_are_one_line(compose, monkeypatch):
    from nao_lab.errors import NaoLabError
    from nao_lab.experiment import run_experiment

    monkeypatch.chdir(ROOT)
    base = ["optimiser=ppo", "reward=getup_height"]
    for args, words in [
        (["task.fall=back", f"optimiser.teachers=[{FRONT}]"], "gets up from the front; this task falls back"),
        (["optimiser.teachers=[nowhere.xml]"], "no such file nowhere.xml"),
        (["task=kick", "reward=kick_sparse", f"optimiser.teachers=[{BACK}]"], "slot get-ups only"),
        ([f"optimiser.teachers=[{BACK}]", "optimiser.init_policy=x.pt"], "two warm starts: choose one"),
        (["reward=getup_discounted", "reward.stand_to_timeout=true"], "stand_to_timeout is for the per-step rewards"),
        (["optimiser.action_mode=residual"], "give them as optimiser.teachers"),
        (["task.fall=either", "optimiser.action_mode=residual", f"optimiser.teachers=[{BACK}]"],
         "exactly one get-up from the front"),
        (["task.fall=back", "optimiser.action_mode=residual", f"optimiser.teachers=[{BACK}]",
          "task.extra_starts=[crouching]"], "extra_starts have no reference get-up"),
    ]:
        with pytest.raises(NaoLabError, match=words):
            run_experiment(compose(*base, *args))


def test_a_delta_policy_is_played_as_trained_and_a_run_starts_from_its_networks(tmp_path):
    """``optimiser.action_mode=delta`` is part of the policy file (mode=evaluate plays it so);
    ``optimiser.init_policy`` takes a run's networks (a checkpoint's critic and action noise too)
    and refuses networks of another shape in one line."""
    from nao_lab.optimisers.ppo import PpoRun, PpoSettings
    from tests.optimisers.test_ppo import _spec
    from nao_lab.rewards.getup import GetUpRewardSettings
    from nao_lab.tasks.getup import GetUpSettings
    from nao_lab.errors import NaoLabError

    from nao_lab.behaviours.neural import NeuralBehaviour

    first = tmp_path / "first"
    r = _run(*SMALL, "optimiser.action_mode=delta", "optimiser.delta_max=5", "optimiser.total_frames=256",
             "optimiser.summary_trials=0", f"hydra.run.dir={first}")
    assert r.returncode == 0, r.stderr[-2000:]
    policy = NeuralBehaviour.load(first / "policy.pt")
    assert policy.shape.action_mode == "delta" and policy.shape.delta_max == 5.0
    r = _run("mode=evaluate", "behaviour=neural", f"behaviour.checkpoint={first / 'policy.pt'}", "evaluate.trials=2",
             "evaluate.workers=1", f"hydra.run.dir={tmp_path / 'eval'}")
    assert r.returncode == 0, r.stderr[-2000:]
    spec = _spec(GetUpSettings(fall="either", timeout=1.0), GetUpRewardSettings(name="getup_height"))
    o = PpoSettings(envs_per_worker=2, frames_per_batch=128, action_mode="delta", delta_max=5.0)
    run = PpoRun(o, spec, spec, tmp_path / "second", "", 1, "get-up")
    ck = torch.load(first / "checkpoint.pt", weights_only=True)
    run.start_from(str(first / "checkpoint.pt"))
    assert all(torch.equal(v, ck["actor"][k]) for k, v in run.actor.state_dict().items())  # the noise's scale too
    assert all(torch.equal(v, ck["critic"][k]) for k, v in run.critic.state_dict().items())
    narrow = PpoSettings(envs_per_worker=2, frames_per_batch=128, hidden=(32,), action_mode="delta")
    wider = PpoRun(narrow, spec, spec, tmp_path / "third", "", 1, "get-up")
    with pytest.raises(NaoLabError, match=r"do not fit this run's \(32, \[32\], 20\)"):
        wider.start_from(str(first / "policy.pt"))
    with pytest.raises(NaoLabError, match=r"^optimiser\.init_policy=.*README\.md: not a policy file"):
        run.start_from(str(ROOT / "README.md"))


def test_noisy_training_trains_in_the_evaluations_world(compose, monkeypatch):
    from nao_lab.config import settings, typed
    from nao_lab.worlds import build_parts
    from nao_lab.training import policy_worlds

    monkeypatch.chdir(ROOT)
    for noisy in (False, True):
        cfg = typed(compose("optimiser=ppo", "reward=getup_height", f"optimiser.noisy_training={str(noisy).lower()}"))
        spec, eval_spec = policy_worlds(cfg, build_parts(cfg), settings(cfg.optimiser))
        assert eval_spec.server.noise_joint > 0 and eval_spec.server.beam_noise_xy > 0
        assert (spec.server == eval_spec.server) == noisy

