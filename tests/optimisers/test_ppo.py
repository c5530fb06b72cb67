"""optimiser=ppo end to end from ``nao-lab``: TorchRL's specs hold, a run leaves its records, a
resume continues exactly as the uninterrupted run, SIGTERM checkpoints, a policy file is
evaluated as a slot behaviour is; the normaliser's statistics are the data's."""

from __future__ import annotations

import csv
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

from nao_lab.config import preset
from nao_lab.optimisers.evaluator import WorldSpec
from nao_lab.rewards.getup import GetUpRewardSettings
from nao_lab.rewards.kick import KickRewardSettings
from nao_lab.tasks.getup import GetUpSettings
from nao_lab.tasks.kick import KickSettings

from tests.conftest import cli_run  # noqa: E402

NAO_LAB = [sys.executable, "-m", "nao_lab.cli"]  # for the runs signalled here; the rest are cli_run forks
SMALL = ["optimiser=ppo", "sim=mujoco", "reward=getup_height", "task.fall=either", "task.timeout=1.0",
         "optimiser.frames_per_batch=128", "optimiser.envs_per_worker=2", "optimiser.epochs=2",
         "optimiser.eval_every=2", "optimiser.eval_episodes=2", "optimiser.checkpoint_every=2",
         "optimiser.summary_trials=4", "evaluate.trials=4", "evaluate.workers=1", "optimiser.logger=none"]


def _run(*args, cwd=None, timeout=300):
    return cli_run(list(args), cwd=cwd or Path.cwd(), timeout=timeout)


def _rows(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _spec(task, reward):
    return WorldSpec(0, preset("sim", "mujoco"), preset("referee", "penetration"), preset("server", "league"), task,
                     reward, True)


@pytest.mark.parametrize("task, reward", [
    (GetUpSettings(fall="either"), GetUpRewardSettings(name="getup_progress")),
    (KickSettings(), KickRewardSettings(name="kick_sparse")),
    (KickSettings(name="targeted_kick"), KickRewardSettings(name="target_distance")),
], ids=["getup", "kick", "targeted_kick"])
def test_torchrls_spec_check_passes_for_every_skill(task, reward):
    from torchrl.envs.utils import check_env_specs

    from nao_lab.optimisers.torch_env import NaoTorchEnv

    env = NaoTorchEnv(_spec(task, reward), envs=2)
    check_env_specs(env)
    td = env.rollout(30, break_when_any_done=False)
    assert td["next", "observation"].shape[:2] == (2, 30) and td["action"].abs().max() <= 1.0
    env.close()


def test_the_normaliser_holds_the_mean_and_variance_of_everything_it_saw():
    from nao_lab.behaviours.neural import PolicyShape, make_networks

    norm, actor, _ = make_networks(PolicyShape(3, 2))
    rng = np.random.default_rng(0)
    parts = [rng.normal([1, -2, 5], [0.5, 2, 10], (n, 3)) for n in (7, 100, 33)]
    for x in parts:
        norm.update(torch.as_tensor(x, dtype=torch.float32))
    every = np.concatenate(parts)
    assert norm.mean.numpy() == pytest.approx(every.mean(0), rel=1e-5)
    assert norm.var.numpy() == pytest.approx(every.var(0), rel=1e-4)
    assert int(norm.count) == len(every)
    z = norm(torch.as_tensor(every, dtype=torch.float32)).numpy()
    assert z.mean(0) == pytest.approx([0, 0, 0], abs=1e-4) and z.std(0) == pytest.approx([1, 1, 1], rel=1e-3)
    assert "0.mean" in actor.state_dict()  # saved with the policy


def test_a_run_leaves_its_records_and_resume_continues_as_the_uninterrupted_run(tmp_path):
    whole, part = tmp_path / "whole", tmp_path / "part"
    r = _run(*SMALL, "optimiser.total_frames=768", f"hydra.run.dir={whole}")
    assert r.returncode == 0, r.stderr[-2000:]
    r = _run(*SMALL, "optimiser.total_frames=256", f"hydra.run.dir={part}")
    assert r.returncode == 0, r.stderr[-2000:]
    r = _run(f"resume={part}", "optimiser.total_frames=768")
    assert r.returncode == 0, r.stderr[-2000:]
    a, b = _rows(whole / "progress.csv"), _rows(part / "progress.csv")
    assert [row["iteration"] for row in a] == [str(i) for i in range(1, 7)]
    same = ("frames", "episodes", "return_mean", "success_rate", "loss_objective", "loss_critic", "action_std")
    assert [[row[k] for k in same] for row in a] == [[row[k] for k in same] for row in b]
    assert 0.5 < float(a[0]["action_std"]) < 0.7  # exp(-0.5) = 0.61 at the start, moved by one update
    wa, wb = (torch.load(d / "policy.pt", weights_only=True)["policy"]["weights"] for d in (whole, part))
    assert all(np.array_equal(wa[k], wb[k]) for k in wa)
    assert [row["iteration"] for row in _rows(whole / "evaluation.csv")] == ["2", "4", "6"]
    summary = json.loads((whole / "summary.json").read_text())
    for key in ("trials", "success_rate", "success_ci95", "duration_mean", "fouls_mean", "result", "result_fitness_mean",
                "wall_time", "stop"):  # a CMA-ES run's keys where they apply
        assert key in summary, key
    assert summary["trials"] == 4 and summary["frames"] == 768
    for name in ("learning.png", "checkpoint.pt", "best_policy.pt"):
        assert (whole / name).stat().st_size > 0, name


def test_sigterm_checkpoints_after_the_iteration_and_exits(tmp_path):
    run = tmp_path / "run"
    proc = subprocess.Popen(NAO_LAB + SMALL + ["optimiser.total_frames=1000000", "optimiser.checkpoint_every=1000",
                                               f"hydra.run.dir={run}"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and len(_rows(run / "progress.csv") if (run / "progress.csv").exists() else []) < 3:
        time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, out[-2000:]
    done = len(_rows(run / "progress.csv"))
    ck = torch.load(run / "checkpoint.pt", weights_only=True)
    assert ck["iteration"] == done >= 3  # no finished iteration lost
    assert "resume with: nao-lab resume=" in out


def test_a_policy_is_evaluated_in_noisy_trials_as_a_slot_behaviour_is(tmp_path, compose, monkeypatch):
    run = tmp_path / "run"
    r = _run(*SMALL, "optimiser.total_frames=128", "optimiser.summary_trials=0", f"hydra.run.dir={run}")
    assert r.returncode == 0, r.stderr[-2000:]
    ev = tmp_path / "eval"
    r = _run("mode=evaluate", "behaviour=neural", f"behaviour.checkpoint={run / 'policy.pt'}", "evaluate.trials=4",
             "evaluate.workers=1", f"hydra.run.dir={ev}")
    assert r.returncode == 0, r.stderr[-2000:]
    result = json.loads((ev / "evaluation.json").read_text())
    assert result["trials"] == 4 and "success_rate" in result and result["behaviour"].endswith("policy.pt")
    assert result["task"]["fall"] == "either" and result["task"]["timeout"] == 1.0  # the policy's own world
    assert result["reward"]["name"] == "getup_height"
    # the same trials again: a deterministic policy, the same seeds
    again = _run("mode=evaluate", "behaviour=neural", f"behaviour.checkpoint={run / 'policy.pt'}", "evaluate.trials=4",
                 "evaluate.workers=1", f"hydra.run.dir={tmp_path / 'eval2'}")
    assert json.loads((tmp_path / "eval2" / "evaluation.json").read_text())["fitness_mean"] == result["fitness_mean"]
    # a key set on the command line goes on top of the policy's world, which keeps the rest
    import nao_lab.played as played_module

    given = ["mode=evaluate", "behaviour=neural", f"behaviour.checkpoint={run / 'policy.pt'}", "task.fall=front"]
    monkeypatch.setattr(played_module, "command_line", lambda: given)
    played = played_module.played_policy(compose(*given))[0]
    assert played.task.fall == "front" and played.task.timeout == 1.0 and played.sim.engine == "mujoco"
    # a world it was not made for (robot type 4 has two toe joints more) is one line
    r = _run("mode=evaluate", "behaviour=neural", f"behaviour.checkpoint={run / 'policy.pt'}", "robot=nao4",
             f"hydra.run.dir={tmp_path / 'eval3'}")
    assert r.returncode == 2 and "the policy takes 32 observations and gives 20 actions" in r.stdout + r.stderr
    # and watched: mode=replay records the policy's episode for Rerun
    r = _run("mode=replay", "behaviour=neural", f"behaviour.checkpoint={run / 'policy.pt'}",
             f"hydra.run.dir={tmp_path / 'replay'}")
    assert r.returncode == 0, r.stderr[-2000:]
    replay = json.loads((tmp_path / "replay" / "replay.json").read_text())
    assert replay["episodes"] == ["replay_0"] and (tmp_path / "replay" / "recording.rrd").stat().st_size > 10000


@pytest.mark.parametrize("args, words", [
    (["mode=evaluate", "behaviour=neural"], "behaviour=neural needs behaviour.checkpoint"),
    (["mode=evaluate", "behaviour=neural", "behaviour.checkpoint=nowhere.pt"], "no such file"),
    (["mode=evaluate", "behaviour=neural", "behaviour.checkpoint=README.md"], "not a policy file"),
    (["optimiser=ppo", "task=kick", "reward=kick_slot_gated"], "kick_slot_gated gates on a behaviour's slots"),
    (["reward=getup_height"], "is a per-step reward, for a policy"),
    (["optimiser=ppo", "optimiser.minibatch=4096"], "exceeds optimiser.frames_per_batch"),
])
def test_bad_input_is_one_line(args, words, compose, tmp_path, monkeypatch):
    """Each refusal is a NaoLabError, which the command line prints as one line with exit code 2
    (tests/test_cli.py checks that path); here before any world or network is built."""
    from nao_lab.errors import NaoLabError
    from nao_lab.experiment import run_experiment

    monkeypatch.chdir(Path(__file__).resolve().parents[2])
    with pytest.raises(NaoLabError, match=words.replace("(", "\\(").replace(".", "\\.")):
        run_experiment(compose(*args))


def test_two_workers_collect_log_to_tensorboard_and_a_killed_worker_is_one_line(tmp_path):
    """MultiSyncCollector over 2 workers; TensorBoard's scalars by config; a worker killed mid-run
    is one line (exit 2) with every finished iteration checkpointed."""
    import psutil

    run = tmp_path / "run"
    proc = subprocess.Popen(NAO_LAB + SMALL + ["optimiser.workers=2", "optimiser.total_frames=1000000",
                                               "optimiser.checkpoint_every=1000", "optimiser.logger=tensorboard",
                                               f"hydra.run.dir={run}"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 300
    while time.time() < deadline and len(_rows(run / "progress.csv") if (run / "progress.csv").exists() else []) < 3:
        time.sleep(0.5)
    if len(_rows(run / "progress.csv") if (run / "progress.csv").exists() else []) < 3:
        proc.kill()  # not a worker killed in the collector's start-up: that hangs TorchRL (see the note of 2026-12-18)
        pytest.fail("the two-worker run made no 3 iterations in 300 s")
    # a worker: of the spawned collector processes (not the resource tracker) the busiest
    workers = [c for c in psutil.Process(proc.pid).children() if "spawn_main" in " ".join(c.cmdline())]
    worker = max(workers, key=lambda c: c.cpu_times().user)
    worker.kill()
    try:
        out, _ = proc.communicate(timeout=120)
    finally:  # a run that hangs is a failure, not an orphan left running
        if proc.poll() is None:
            for child in psutil.Process(proc.pid).children(recursive=True):
                child.kill()
            proc.kill()
    assert proc.returncode == 2, out[-2000:]
    line = [ln for ln in out.splitlines() if "[ERROR]" in ln]
    assert len(line) == 1 and "a collector worker failed" in line[0] and "resume=" in line[0]
    rows = _rows(run / "progress.csv")
    assert [int(r["frames"]) for r in rows[:2]] == [128, 256] and "2 worker(s)" in out
    assert torch.load(run / "checkpoint.pt", weights_only=True)["iteration"] == len(rows) >= 3
    assert list((run / "tensorboard").glob("events.out.tfevents.*"))


def test_the_workers_act_with_the_weights_of_the_last_update(tmp_path):
    """MultiSyncCollector's workers get the new weights (the normaliser's statistics included)
    after every update: a near-deterministic policy's actions in a batch are the actor's of the
    weights that update left, not the first ones."""
    import copy

    from nao_lab.behaviours.networks import make_networks  # noqa: F401  (the modules the workers unpickle)
    from nao_lab.optimisers.ppo import PpoRun, PpoSettings

    class Spy(PpoRun):
        seen: list = []

        def _update(self, batch):
            self.seen.append((batch.clone(), copy.deepcopy(self.actor_body)))
            return super()._update(batch)

    o = PpoSettings(workers=2, envs_per_worker=2, frames_per_batch=64, minibatch=32, epochs=2, lr=1e-2,
                    init_log_std=-10.0, total_frames=192, eval_every=100, checkpoint_every=100, summary_trials=0,
                    logger="none")
    spec = _spec(GetUpSettings(timeout=1.0), GetUpRewardSettings(name="getup_height"))
    run = Spy(o, spec, spec, tmp_path, "", 2, "get-up")
    run.run()
    (b0, first), (b1, _), (b2, _) = run.seen
    after_first_update = run.seen[1][1]
    with torch.no_grad():
        def acts(body, b):
            return torch.tanh(body(b["observation"]))
        assert torch.allclose(acts(first, b0), b0["action"], atol=1e-3)
        assert torch.allclose(acts(after_first_update, b1), b1["action"], atol=1e-3)
        assert not torch.allclose(acts(first, b1), b1["action"], atol=1e-3)

