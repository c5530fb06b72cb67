"""PPO's lean update (``LeanClipLoss``): the same losses and gradients as TorchRL's ``ClipPPOLoss``
on the same minibatch, for either action distribution; so the speed (make bench) costs nothing of
the dissertation's settings."""

from __future__ import annotations

from dataclasses import replace

import pytest
import torch
from tensordict import TensorDict

from nao_lab.bench import _ppo_spec
from nao_lab.optimisers.ppo import PpoRun, PpoSettings


@pytest.mark.parametrize("distribution", ["tanh_normal", "clipped_normal"])
@pytest.mark.parametrize("normalize", [True, False])
def test_the_lean_loss_is_torchrls_clip_loss(tmp_path, distribution, normalize):
    o = PpoSettings(distribution=distribution, normalize_advantage=normalize)
    run = PpoRun(o, _ppo_spec(), _ppo_spec(), tmp_path, "", 1, "get-up")
    assert run.lean is not None
    torch.manual_seed(3)
    n = 64
    obs = torch.randn(n, run.obs_dim) * 3
    with torch.no_grad():
        loc, scale = run.actor_net(obs)
        # actions away from the old policy's mean, so that some ratios leave the clip range
        action = torch.tanh(loc + 3 * scale * torch.randn_like(loc)) if distribution == "tanh_normal" else \
            loc + 3 * scale * torch.randn_like(loc)
        old = run.actor.get_dist(TensorDict({"observation": obs, "loc": loc, "scale": scale}, [n])).log_prob(action)
        old = old + 0.3 * torch.randn_like(old)  # an older policy's
    batch = TensorDict({"observation": obs, "action": action, "action_log_prob": old,
                        "advantage": torch.randn(n, 1) * 2 + 0.5, "value_target": torch.randn(n, 1)}, [n])
    params = list(run.loss.parameters())

    def grads(losses):
        for p in params:
            p.grad = None
        (losses["loss_objective"] + losses["loss_critic"]).backward()
        return [None if p.grad is None else p.grad.clone() for p in params]

    theirs = run.loss(batch.clone())
    g_theirs = grads(theirs)
    mine = run.lean(*run.lean.tensors(batch))
    g_mine = grads(mine)
    for k in ("loss_objective", "loss_critic", "clip_fraction", "kl_approx"):
        assert float(mine[k].detach()) == pytest.approx(float(theirs[k].detach()), rel=1e-5, abs=1e-7), k
    assert 0 < float(theirs["clip_fraction"]) < 1  # the clip is exercised
    for a, b in zip(g_theirs, g_mine):
        assert (a is None) == (b is None)
        if a is not None:
            assert torch.allclose(a, b, rtol=1e-4, atol=1e-7)


def test_an_entropy_bonus_keeps_torchrls_loss(tmp_path):
    run = PpoRun(PpoSettings(entropy=0.01), _ppo_spec(), _ppo_spec(), tmp_path, "", 1, "get-up")
    assert run.lean is None


def _batches(run, kind: str, n: int):
    run.collector_kind = kind
    collector = run._collector(5)
    try:
        collector.set_seed(11)
        collector.reset()
        torch.manual_seed(2)
        it = iter(collector)
        return [next(it) for _ in range(n)]
    finally:
        collector.shutdown()


def test_the_lean_collector_gives_torchrls_batches(tmp_path):
    # short episodes (0.4 s), so that worlds end and reset inside and across the batches
    spec = replace(_ppo_spec(), task=replace(_ppo_spec().task, timeout=0.4))
    o = PpoSettings(envs_per_worker=4, frames_per_batch=128)
    run = PpoRun(o, spec, spec, tmp_path, "", 1, "get-up")
    theirs, mine = _batches(run, "torchrl", 3), _batches(run, "lean", 3)
    ended = 0
    for a, b in zip(theirs, mine):
        assert a.batch_size == b.batch_size == torch.Size([4, 32])
        keys = {k for k in a.keys(True, True) if "collector" not in k}
        assert keys == set(b.keys(True, True))
        for k in keys:
            assert a[k].dtype == b[k].dtype, k
            torch.testing.assert_close(a[k], b[k], rtol=0, atol=0, equal_nan=True, msg=str(k))  # a failed get-up's score is NaN
        ended += int(a["next", "done"].sum())
    assert ended > 0  # resets happened inside the batches


def test_the_compiled_loss_is_the_lean_loss(tmp_path):
    run = PpoRun(PpoSettings(), _ppo_spec(), _ppo_spec(), tmp_path, "", 1, "get-up")
    assert run.update_kind == "compiled"  # optimiser.compile's default
    torch.manual_seed(4)
    n = 64
    obs = torch.randn(n, run.obs_dim) * 3
    with torch.no_grad():
        loc, scale = run.actor_net(obs)
        action = torch.tanh(loc + 2 * scale * torch.randn_like(loc))
    minibatch = (run.norm(obs), torch.atanh(action.clamp(-0.999, 0.999)), torch.randn(n), torch.randn(n) - 20,
                 torch.randn(n, 1), torch.randn(n, 1))
    params = list(run.loss.parameters())
    out = []
    for kind in ("lean", "compiled"):
        for p in params:
            p.grad = None
        losses = run.updates[kind](*minibatch)
        (losses["loss_objective"] + losses["loss_critic"]).backward()
        out.append((losses, [None if p.grad is None else p.grad.clone() for p in params]))
    (eager, g_eager), (compiled, g_compiled) = out
    for k in ("loss_objective", "loss_critic", "clip_fraction", "kl_approx"):
        assert float(compiled[k].detach()) == pytest.approx(float(eager[k].detach()), rel=1e-5, abs=1e-7), k
    for a, b in zip(g_eager, g_compiled):
        assert (a is None) == (b is None)
        if a is not None:
            assert torch.allclose(a, b, rtol=1e-4, atol=1e-6)
    assert any(a is not None and float(a.abs().sum()) > 0 for a in g_eager)


def test_a_machine_that_cannot_compile_gets_one_warning_and_the_eager_loss(tmp_path, monkeypatch, caplog):
    run = PpoRun(PpoSettings(), _ppo_spec(), _ppo_spec(), tmp_path, "", 1, "get-up")

    def no_compiler(fn, **kwargs):
        def fails(*args):
            raise RuntimeError("InvalidCxxCompiler: No working C++ compiler found")
        return fails

    monkeypatch.setattr(torch, "compile", no_compiler)
    torch.manual_seed(5)
    n = 64
    minibatch = (torch.randn(n, run.obs_dim), torch.randn(n, run.act_dim), torch.randn(n), torch.randn(n),
                 torch.randn(n, 1), torch.randn(n, 1))
    with caplog.at_level("WARNING", logger="nao_lab"):
        first = run.updates["compiled"](*minibatch)
        second = run.updates["compiled"](*minibatch)
    eager = run.updates["lean"](*minibatch)
    for k in ("loss_objective", "loss_critic"):
        assert float(first[k].detach()) == float(second[k].detach()) == float(eager[k].detach())
    warnings = [r for r in caplog.records if "could not be compiled" in r.getMessage()]
    assert len(warnings) == 1 and "No working C++ compiler" in warnings[0].getMessage()
