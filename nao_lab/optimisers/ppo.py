"""PPO with TorchRL (``optimiser=ppo``): a policy network trained on a task's environment.

One iteration: the collector (``Collector`` in this process for one worker, ``MultiSyncCollector``
over ``workers`` processes otherwise) gathers ``frames_per_batch`` frames with the current
policy; GAE (gamma, lambda) gives the advantages; ``ClipPPOLoss`` is minimised for ``epochs``
passes over shuffled minibatches; the observation normaliser then takes in the batch's
observations (after the update, so the update sees the statistics the batch was collected
with) and the workers get the new weights. Defaults are the dissertation's Table 5.2.

A run directory holds ``progress.csv`` (a row per iteration: frames, mean return, episode
length, success rate, score, fouls, frames/s, losses; TorchRL's CSV logger writes its own
``csv/`` scalars too, or TensorBoard's with ``logger=tensorboard``), ``evaluation.csv`` (the
deterministic policy over a fixed set of seeds every ``eval_every`` iterations),
``learning.png``, ``checkpoint.pt`` every ``checkpoint_every`` iterations (atomic), ``policy.pt``
(the last policy) and ``best_policy.pt`` (the best evaluated), and ``summary.json`` at the end.

Resuming: at each checkpoint boundary the environments are re-seeded (from the run's seed and
the iteration) and reset, and the checkpoint keeps the networks, the normaliser, Adam's state,
the counters and the RNG states, so ``resume=<run dir>`` on one worker continues exactly as the
uninterrupted run would have (tested). An episode under way at a boundary is cut there (it
counts as truncated: its value is bootstrapped).
"""

from __future__ import annotations

import csv
import logging
import math
import signal
import threading
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import torch

from nao_lab.behaviours.neural import ActionMode, Distribution, NeuralBehaviour, PolicyShape, make_networks, policy_record
from nao_lab.behaviours.networks import SamplingPolicy
from nao_lab.errors import NaoLabError
from nao_lab.optimisers.imitation import clone, demonstrate, load_teachers, references
from nao_lab.optimisers.torch_env import NaoTorchEnv, outcome_figures
from nao_lab.paths import project_path
from nao_lab.optimisers.ppo_settings import Logger, PpoSettings  # noqa: F401  (PpoSettings: this optimiser's)
from nao_lab.plain_files import load_tensors, save_tensors
from nao_lab.plots import plot_learning
from nao_lab.robot import robot_of
from nao_lab import tasks
from nao_lab.tasks import PolicyRunner, policy_env

log = logging.getLogger("nao_lab")
CHECKPOINT = "checkpoint.pt"
CHECKPOINT_KEYS = ("iteration", "frames", "wall", "actor", "critic", "optim", "torch_rng", "config", "policy")
PROGRESS_KEYS = ("iteration", "frames", "episodes", "return_mean", "length_mean", "success_rate", "score_mean",
                 "fouls_mean", "frames_per_s", "collect_s", "update_s", "loss_objective", "loss_critic",
                 "loss_entropy", "entropy", "kl", "clip_fraction", "action_std", "wall_time")
IMITATION_KEYS = ("round", "epoch", "episodes", "stood", "samples", "actor_mse", "critic_mse")
EVAL_KEYS = ("iteration", "frames", "episodes", "return_mean", "success_rate", "score_mean", "fouls_mean",
             "final_height_mean")


class EnvMaker:
    """A picklable ``create_env_fn`` for the collector's workers: ``envs`` worlds in one batched env."""

    def __init__(self, spec, observe_action: bool, seed: int, envs: int, shape=None) -> None:
        self.spec, self.observe_action, self.seed, self.envs, self.shape = spec, observe_action, seed, envs, shape

    def __call__(self):
        torch.set_num_threads(1)  # a worker's policy is small: threads only contend for the 2 cores
        return NaoTorchEnv(self.spec, self.observe_action, self.seed, self.envs, self.shape)


def boundary_seed(seed: int, iteration: int) -> int:
    """The environments' seed from checkpoint boundary ``iteration`` on (0: the start)."""
    return int(np.random.SeedSequence([seed, iteration]).generate_state(1)[0] & 0x7FFFFFFF)


@dataclass
class PpoSummary:
    figures: dict
    iterations: int
    frames: int


class PpoRun:
    """One training run in ``out_dir``; ``run(checkpoint)`` trains to the budget (or resumes)."""

    def __init__(self, o: PpoSettings, spec, eval_spec, out_dir: Path, config_yaml: str, workers: int,
                 skill: str) -> None:
        self.o, self.spec, self.eval_spec, self.out_dir = o, spec, eval_spec, Path(out_dir)
        self.config_yaml, self.workers, self.skill = config_yaml, workers, skill
        torch.set_num_threads(1)
        torch.manual_seed(o.seed)
        probe = policy_env(spec, o.observe_action)
        self.obs_dim, self.act_dim = probe.observation_space.shape[0], probe.action_space.shape[0]
        probe.close()
        self.shape = o.shape(self.obs_dim, self.act_dim, self._references())
        self._build()
        self.iteration = self.frames = 0
        self.wall = 0.0
        self.best_eval = -math.inf
        self.imitation_frames = 0  # the teachers' demonstrated cycles (optimiser.teachers), apart from the budget

    def _references(self) -> tuple[tuple[str, str], ...]:
        """A residual policy's reference get-ups (the teachers' files, one per side), carried in
        its policy file."""
        if self.o.action_mode != ActionMode.residual:
            return ()
        return references(load_teachers(self.o.teachers, self.spec.task, robot_of(self.spec.robot_type)),
                          self.spec.task)

    # -- the networks and the loss ---------------------------------------------------------------
    def _build(self) -> None:
        from tensordict.nn import AddStateIndependentNormalScale, TensorDictModule
        from torchrl.data import Bounded
        from torchrl.modules import IndependentNormal, ProbabilisticActor, TanhNormal, ValueOperator
        from torchrl.objectives import ClipPPOLoss
        from torchrl.objectives.value import GAE

        o = self.o
        self.norm, self.actor_body, self.critic_body = make_networks(self.shape)
        critic_body = self.critic_body
        scale = AddStateIndependentNormalScale(self.act_dim, init_value=o.init_log_std)
        self.actor_net = torch.nn.Sequential(self.actor_body, scale)  # observation -> (loc, scale)
        module = TensorDictModule(self.actor_net, in_keys=["observation"], out_keys=["loc", "scale"])
        tanh = o.distribution == Distribution.tanh_normal
        dist_class, dist_kwargs = (TanhNormal, {"low": -1.0, "high": 1.0}) if tanh else (IndependentNormal, {})
        self.actor = ProbabilisticActor(
            module, in_keys=["loc", "scale"], spec=Bounded(-1.0, 1.0, shape=(self.act_dim,)),
            distribution_class=dist_class, distribution_kwargs=dist_kwargs, return_log_prob=True)
        self.scale = scale
        self.sampler = SamplingPolicy(self.actor_body, scale, tanh)
        self.critic = ValueOperator(critic_body, in_keys=["observation"])
        self.loss = ClipPPOLoss(self.actor, self.critic, clip_epsilon=o.clip, entropy_bonus=o.entropy > 0,
                                entropy_coeff=o.entropy if o.entropy > 0 else None, critic_coeff=o.critic_coeff,
                                normalize_advantage=o.normalize_advantage, functional=False)
        self.gae = GAE(gamma=o.gamma, lmbda=o.lmbda, value_network=self.critic, average_gae=False)
        # ClipPPOLoss's own terms on plain tensors (no entropy bonus: Table 5.2's); with one, TorchRL's
        # (the bodies are Sequential(normaliser, MLP): make_networks)
        self.lean = None if o.entropy > 0 else LeanClipLoss(
            self.norm, self.actor_body[1], scale, self.critic_body[1], tanh, o.clip, o.critic_coeff, o.normalize_advantage)
        # the ways to compute a minibatch's loss, the same numbers (tests/optimisers/test_ppo_speed.py); make
        # bench times each on one batch by setting update_kind
        self.updates = {"torchrl": None, "lean": self.lean,
                        "compiled": CompiledLoss(self.lean) if self.lean is not None else None}
        self.update_kind = "torchrl" if self.lean is None else ("compiled" if o.compile else "lean")
        self.collector_kind = "lean"  # one process: LeanCollector, TorchRL's Collector's batches (make bench: "torchrl")
        # fused: Adam's step in one kernel, a quarter of the foreach step's time here (the same update rule)
        self.optim = torch.optim.Adam(self.loss.parameters(), lr=o.lr, fused=True)

    def _collector(self, seed: int):
        from torchrl.collectors import Collector, MultiSyncCollector

        o = self.o
        if self.workers <= 1:
            maker = EnvMaker(self.spec, o.observe_action, seed, o.envs_per_worker, self.shape)
            if self.collector_kind == "lean":
                return LeanCollector(maker, self.sampler, o.frames_per_batch)
            return Collector(maker, self.sampler, frames_per_batch=o.frames_per_batch, total_frames=-1)
        makers = [EnvMaker(self.spec, o.observe_action, seed + k, o.envs_per_worker, self.shape) for k in range(self.workers)]
        return MultiSyncCollector(makers, self.sampler, frames_per_batch=o.frames_per_batch, total_frames=-1)

    # -- checkpoints --------------------------------------------------------------------------
    def _state(self) -> dict:
        return {"iteration": self.iteration, "frames": self.frames, "wall": self.wall, "best_eval": self.best_eval,
                "actor": self.actor.state_dict(), "critic": self.critic.state_dict(), "optim": self.optim.state_dict(),
                "torch_rng": torch.get_rng_state(), "config": self.config_yaml, "settings": asdict(self.o),
                "policy": self.policy(), "workers": self.workers,
                "imitation_frames": self.imitation_frames}

    def policy(self) -> dict:
        return policy_record(self.shape, self.actor_body, self.config_yaml, self.o.observe_action)

    def _save(self, name: str, data: dict) -> None:
        """Atomic, plain data only (``nao_lab.plain_files``: read back weights-only)."""
        save_tensors(self.out_dir / name, data)

    def save_checkpoint(self) -> None:
        self._save(CHECKPOINT, self._state())
        self._save("policy.pt", {"policy": self.policy()})

    @staticmethod
    def load_checkpoint(run_dir: Path) -> dict:
        path = Path(run_dir) / CHECKPOINT
        if not path.exists():
            raise NaoLabError(f"resume={run_dir}: no {CHECKPOINT} there (a PPO run writes one every "
                              "optimiser.checkpoint_every iterations)")
        ck = load_tensors(path, f"resume={run_dir}")  # weights-only: a crafted file is refused unread
        missing = [k for k in CHECKPOINT_KEYS if k not in ck]
        if missing:
            raise NaoLabError(f"resume={run_dir}: {CHECKPOINT} does not hold a PPO run's state (no {', '.join(missing)})")
        return ck

    def restore(self, ck: dict) -> None:
        try:
            self.actor.load_state_dict(ck["actor"])
            self.critic.load_state_dict(ck["critic"])
            self.optim.load_state_dict(ck["optim"])
        except (RuntimeError, KeyError, TypeError, ValueError) as err:  # another run's networks, or a damaged file
            raise NaoLabError(f"resume={self.out_dir}: {CHECKPOINT}'s networks do not fit this run's "
                              f"({type(err).__name__}: {str(err).strip().splitlines()[0][:160] if str(err).strip() else ''})") from None
        self.iteration, self.frames, self.wall = ck["iteration"], ck["frames"], ck["wall"]
        self.best_eval = ck.get("best_eval", -math.inf)
        self.imitation_frames = ck.get("imitation_frames", 0)
        self._rng = ck["torch_rng"]
        refs = tuple(tuple(r) for r in ck["policy"]["shape"].get("references", ()))
        if refs != self.shape.references:  # a residual run goes on with the references it began with
            log.warning("the teachers' files have changed since this run began: it continues with the references "
                        "its checkpoint carries")
            self.shape = replace(self.shape, references=refs)
        for name in ("progress.csv", "evaluation.csv"):
            _truncate_csv(self.out_dir / name, self.iteration)

    # -- the loop -------------------------------------------------------------------------------
    def run(self, checkpoint: dict | None = None) -> PpoSummary:
        """Train to the budget. Ctrl-C or SIGTERM: the iteration under way finishes (its frames
        are collected in a second or two), a checkpoint is written there and the run exits
        (``KeyboardInterrupt``); a second one stops at once, keeping the last checkpoint."""
        o = self.o
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._rng = None
        if checkpoint is not None:
            self.restore(checkpoint)
        elif o.init_policy:
            self.start_from(o.init_policy)
        elif o.teachers:
            self.imitate()
        logger = self._logger()
        collector = self._collector(boundary_seed(o.seed, self.iteration))
        stop = None
        failure: BaseException | None = None
        with _StopRequest() as request, _Watchdog(collector) as watchdog:
            try:
                collector.set_seed(boundary_seed(o.seed, self.iteration))
                collector.reset()
                if self._rng is not None:
                    torch.set_rng_state(self._rng)
                t_start = time.perf_counter() - self.wall
                batches = iter(collector)
                while stop is None:
                    t_batch = time.perf_counter()
                    try:
                        batch = next(batches)
                    except Exception as err:
                        if request.made:  # a worker took the Ctrl-C too: the finished iterations stand
                            stop = "interrupted"
                            break
                        failure = err  # a worker died (killed, out of memory): keep what is finished
                        stop = "a collector worker failed"
                        break
                    collect_s = time.perf_counter() - t_batch
                    t_update = time.perf_counter()
                    row = self._update(batch)
                    if self.workers > 1:  # the workers' copies take the new weights and statistics
                        collector.update_policy_weights_()
                    update_s = time.perf_counter() - t_update
                    self.iteration += 1
                    n = batch.numel()
                    self.frames += n
                    self.wall = time.perf_counter() - t_start
                    row.update(iteration=self.iteration, frames=self.frames,
                               frames_per_s=n / max(collect_s + update_s, 1e-9), collect_s=collect_s,
                               update_s=update_s, wall_time=self.wall)
                    self._log(row, logger)
                    if self.iteration % o.eval_every == 0:
                        self.evaluate()
                    stop = "interrupted" if request.made else self._stop()
                    if self.iteration % o.checkpoint_every == 0 and stop is None:
                        # the boundary: fresh, re-seeded episodes, what a resume starts from
                        collector.set_seed(boundary_seed(o.seed, self.iteration))
                        collector.reset()
                        self.save_checkpoint()
            except _WorkerLost as err:  # a worker died where TorchRL would have waited for it for ever
                failure, stop = err, "a collector worker failed"
            finally:
                watchdog.stop()
                try:
                    collector.shutdown()
                except Exception:  # a worker already gone: nothing more to shut
                    pass
            self.save_checkpoint()  # at the end, or where the interrupt came: a resume re-seeds from here
        if failure is not None:
            first = str(failure).strip().splitlines()
            raise NaoLabError(f"a collector worker failed ({type(failure).__name__}: {first[0] if first else ''}); the "
                              f"{self.iteration} finished iterations are checkpointed: nao-lab resume={self.out_dir}")
        if stop == "interrupted":
            self.finish(stop)
            log.warning("interrupted after iteration %d (%d frames; checkpoint kept); resume with: nao-lab resume=%s",
                        self.iteration, self.frames, self.out_dir)
            raise KeyboardInterrupt
        log.info("stopped after iteration %d (%d frames, %.0f s): %s", self.iteration, self.frames, self.wall, stop)
        return self.finish(stop)

    def start_from(self, path: str) -> None:
        """``optimiser.init_policy``: the networks of an earlier run (a checkpoint's critic too, and
        the normaliser's statistics); one line if the file does not fit these networks."""

        file = project_path(path)
        data = NeuralBehaviour.read(file, "optimiser.init_policy")  # one line for a missing, foreign or unsafe file
        behaviour = NeuralBehaviour.from_record(data.get("policy"), f"optimiser.init_policy={path}", str(file))
        if (behaviour.shape.observations, behaviour.shape.actions, tuple(behaviour.shape.hidden)) != \
                (self.shape.observations, self.shape.actions, tuple(self.shape.hidden)):
            raise NaoLabError(f"optimiser.init_policy={path}: its networks ({behaviour.shape.observations} observations, "
                              f"hidden {list(behaviour.shape.hidden)}, {behaviour.shape.actions} actions) do not fit "
                              f"this run's ({self.shape.observations}, {list(self.shape.hidden)}, {self.shape.actions})")
        self.actor_body.load_state_dict({k: torch.as_tensor(v) for k, v in behaviour.weights.items()})
        if "critic" in data:  # a checkpoint: its value network too (the same shape: checked above)
            self.critic.load_state_dict(data["critic"])
            prefix = "module.0.module.1."  # the learned action noise (the policy file has only the body)
            self.scale.load_state_dict({k[len(prefix):]: v for k, v in data["actor"].items() if k.startswith(prefix)})
        log.info("starting from the networks of %s", path)

    def imitate(self) -> None:
        """The warm start (``optimiser.teachers``; nao_lab/optimisers/imitation.py): demonstrations,
        cloning, DAgger rounds; ``imitation.csv`` gets a row per epoch, ``evaluation.csv`` the
        clone's evaluation at iteration 0, and a checkpoint keeps the clone (a resume starts there)."""
        o = self.o
        teachers = load_teachers(o.teachers, self.spec.task, robot_of(self.spec.robot_type))
        gen = torch.Generator().manual_seed(o.seed)
        squash = o.distribution == Distribution.tanh_normal
        demos = None
        for rnd in range(o.imitation_rounds + 1):
            t0 = time.perf_counter()
            student = self.behaviour() if rnd else None
            more = demonstrate(self.spec, o.observe_action, self.shape, teachers, o.teacher_episodes, o.seed + rnd, o.gamma,
                               o.teacher_noise, student)
            log.info("imitation round %d: %d episodes, %d cycles (%s stood, %.0f s)", rnd, more.episodes, len(more.obs),
                     f"{more.stood}/{more.episodes}", time.perf_counter() - t0)
            demos = more if demos is None else demos.join(more)
            self.norm.update(torch.as_tensor(more.obs))
            rows = clone(self.actor_body, self.critic_body, squash, demos, o.imitation_epochs,
                         o.imitation_lr, o.imitation_minibatch, gen)
            for row in rows:
                _append_csv(self.out_dir / "imitation.csv", IMITATION_KEYS,
                            dict(row, round=rnd, episodes=demos.episodes, stood=more.stood))
            log.info("imitation round %d: actor mse %.4f, critic mse %.4f after %d epochs", rnd, rows[-1]["actor_mse"],
                     rows[-1]["critic_mse"], len(rows))
        self.imitation_frames = len(demos.obs)
        self.evaluate()
        self.save_checkpoint()

    def _stop(self) -> str | None:
        o = self.o
        if self.frames >= o.total_frames:
            return f"optimiser.total_frames={o.total_frames} reached"
        if o.max_wall_time > 0 and self.wall >= o.max_wall_time:
            return f"optimiser.max_wall_time={o.max_wall_time:g} s reached"
        return None

    def _update(self, batch) -> dict:
        o = self.o
        with torch.no_grad():
            self.gae(batch)
            flat = batch.reshape(-1)
            flat.set("action_log_prob", self.actor.get_dist(flat).log_prob(flat["action"]))
        sums: dict[str, float] = {}
        steps = 0
        params = list(self.loss.parameters())
        lean = self.updates[self.update_kind]
        if lean is not None:
            tensors = lean.tensors(flat)  # the batch's columns once, not a TensorDict per minibatch
        for _ in range(o.epochs):
            perm = torch.randperm(flat.numel())
            for idx in perm.split(o.minibatch):
                losses = lean(*(t[idx] for t in tensors)) if lean is not None else self.loss(flat[idx])
                total = losses["loss_objective"] + losses["loss_critic"]
                if "loss_entropy" in losses.keys():
                    total = total + losses["loss_entropy"]
                self.optim.zero_grad(set_to_none=True)
                total.backward()
                if o.max_grad_norm > 0:
                    torch.nn.utils.clip_grad_norm_(params, o.max_grad_norm, foreach=False)  # faster for 8 small tensors
                self.optim.step()
                for k in ("loss_objective", "loss_critic", "loss_entropy", "entropy", "kl_approx", "clip_fraction"):
                    if k in losses.keys():
                        sums[k] = sums.get(k, 0.0) + float(losses[k].detach().mean())
                steps += 1
        self.norm.update(flat["observation"])
        return self._batch_figures(flat, {k: v / steps for k, v in sums.items()})

    def _batch_figures(self, flat, losses: dict) -> dict:
        done = flat["next", "done"].reshape(-1)
        ended = int(done.sum())

        def mean(key: str):
            if not ended:
                return None
            v = flat["next", key].reshape(-1)[done]
            v = v[torch.isfinite(v)]
            return float(v.mean()) if len(v) else None

        with torch.no_grad():  # the action noise's mean standard deviation, through the module's own mapping
            std = float(self.scale(torch.zeros(self.act_dim))[1].mean())
        return {"episodes": ended, "return_mean": mean("episode_return"), "length_mean": mean("episode_length"),
                "success_rate": mean("success"), "score_mean": mean("score"), "fouls_mean": mean("fouls"),
                "loss_objective": losses.get("loss_objective"), "loss_critic": losses.get("loss_critic"),
                "loss_entropy": losses.get("loss_entropy"), "entropy": losses.get("entropy"),
                "kl": losses.get("kl_approx"), "clip_fraction": losses.get("clip_fraction"), "action_std": std}

    # -- records ------------------------------------------------------------------------------
    def _logger(self):
        if self.o.logger == Logger.none:
            return None
        if self.o.logger == Logger.tensorboard:
            from torchrl.record.loggers.tensorboard import TensorboardLogger

            return TensorboardLogger(exp_name="tensorboard", log_dir=str(self.out_dir))
        from torchrl.record.loggers.csv import CSVLogger

        return CSVLogger(exp_name="csv", log_dir=str(self.out_dir))

    def _log(self, row: dict, logger) -> None:
        _append_csv(self.out_dir / "progress.csv", PROGRESS_KEYS, row)
        if logger is not None:
            for k, v in row.items():
                if v is not None and k not in ("iteration",):
                    logger.log_scalar(k, float(v), step=self.frames)
        log.info("iteration %d: %d frames, %d episodes, return %s, success %s, score %s, %.0f frames/s",
                 self.iteration, self.frames, row["episodes"], _fmt(row["return_mean"]), _fmt(row["success_rate"]),
                 _fmt(row["score_mean"]), row["frames_per_s"])

    def behaviour(self) -> NeuralBehaviour:
        p = self.policy()
        return NeuralBehaviour(PolicyShape(**p["shape"]), p["weights"], p["config"], p["observe_action"])

    def evaluate(self) -> dict:
        """The deterministic policy over seeds 0..eval_episodes-1 of the training world."""
        env = policy_env(self.spec, self.o.observe_action)
        runner, b = PolicyRunner(env), self.behaviour()
        try:
            outs = [runner.run(b, seed) for seed in range(self.o.eval_episodes)]
        finally:
            env.close()
        figs = np.array([outcome_figures(x) for x in outs], float)
        score = figs[:, 1][np.isfinite(figs[:, 1])]
        row = {"iteration": self.iteration, "frames": self.frames, "episodes": len(outs),
               "return_mean": float(np.nanmean([x.fitness for x in outs])), "success_rate": float(figs[:, 0].mean()),
               "score_mean": float(score.mean()) if len(score) else None, "fouls_mean": float(figs[:, 2].mean()),
               # the get-up's head at the end: a policy that sits ends near 0.3 m, one that stands at 0.54
               "final_height_mean": float(np.mean([x.final_height for x in outs])) if hasattr(outs[0], "final_height") else None}
        _append_csv(self.out_dir / "evaluation.csv", EVAL_KEYS, row)
        value = _eval_value(row)
        if value > self.best_eval:
            self.best_eval = value
            self._save("best_policy.pt", {"policy": self.policy(), "iteration": self.iteration, "evaluation": row})
        log.info("evaluation at iteration %d: success %s, score %s, fitness %s", self.iteration,
                 _fmt(row["success_rate"]), _fmt(row["score_mean"]), _fmt(row["return_mean"]))
        return row

    def finish(self, stop: str | None) -> PpoSummary:
        kind = tasks.kind(self.spec.task)
        plot_learning(self.out_dir / "learning.png", self.out_dir / "progress.csv", self.out_dir / "evaluation.csv",
                      kind.title, kind.success_first, kind.score_label)
        return PpoSummary({"stop": stop}, self.iteration, self.frames)


class LeanCollector:
    """The one-process collector (``optimiser.workers=1``): TorchRL's ``Collector`` on a
    ``NaoTorchEnv`` gives the same batches, key for key and number for number (tests/optimisers/
    test_ppo_speed.py), but builds and copies TensorDicts at every step (about 1 ms a step of 16
    worlds by profile); this one fills plain arrays and builds one TensorDict a batch
    (``NaoTorchEnv.collect``): make bench measured it 18% faster with the other core busy, 2% on
    a quiet machine. Several workers keep TorchRL's ``MultiSyncCollector``. Its construction
    resets the worlds, as TorchRL's does."""

    def __init__(self, make_env, sampler: SamplingPolicy, frames_per_batch: int) -> None:
        self.env, self.sampler = make_env(), sampler
        self.steps = frames_per_batch // self.env.batch_size[0]
        self.env.reset()

    def set_seed(self, seed: int) -> int:
        return self.env.set_seed(seed)

    def reset(self) -> None:
        self.env.reset()

    def __iter__(self):
        while True:
            yield self.env.collect(self.sampler.sample, self.steps)

    def shutdown(self) -> None:
        self.env.close()


class _WorkerLost(Exception):
    """A collector worker's process ended while the run needed it (killed, out of memory)."""


class LeanClipLoss:
    """TorchRL's ``ClipPPOLoss`` (clip on the log-ratio, the advantages standardised per minibatch
    as its ``_standardize`` does, the critic's smooth L1 times ``critic_coeff``, means over the
    minibatch) computed on plain tensors: the same numbers and gradients (tests/optimisers/
    test_ppo_speed.py holds it to TorchRL's), without the per-minibatch TensorDict clones, key
    lookups and logging reductions that were most of an update's time. Two more things are done once
    a batch rather than each minibatch: the observations normalised (the normaliser's statistics move
    only after the update), and the part of a ``TanhNormal`` action's log-probability that depends on
    the action alone (the pre-squash value ``u = atanh(a)``, a clamped at 1 - 1e-6 as TorchRL's safe
    atanh does, and the squash's log-Jacobian ``2 (log 2 - u - softplus(-2u))``), leaving each
    minibatch the Normal's log-density at ``u``."""

    HALF_LOG_2PI = 0.5 * math.log(2 * math.pi)

    def __init__(self, norm, actor_mlp, scale, critic_mlp, tanh: bool, clip: float, critic_coeff: float,
                 normalize: bool) -> None:
        self.norm, self.actor_mlp, self.scale, self.critic_mlp = norm, actor_mlp, scale, critic_mlp
        self.tanh = tanh  # TanhNormal actions (else IndependentNormal's)
        self.bounds = (math.log1p(-clip), math.log1p(clip))
        self.critic_coeff, self.normalize = critic_coeff, normalize

    def tensors(self, flat) -> tuple:
        """(normalised observation, pre-squash action, its log-Jacobian, old log-prob, advantage, value
        target) of a batch."""
        with torch.no_grad():
            z = self.norm(flat["observation"])
            a = flat["action"]
            if self.tanh:
                lim = 1.0 - torch.finfo(a.dtype).resolution
                u = a.clamp(-lim, lim).atanh()
                jacobian = (2 * (math.log(2.0) - u - torch.nn.functional.softplus(-2 * u))).sum(-1)
            else:
                u, jacobian = a, torch.zeros(a.shape[:-1], dtype=a.dtype)
        return (z, u, jacobian, flat["action_log_prob"], flat["advantage"], flat["value_target"])

    def __call__(self, z, u, jacobian, old_log_prob, advantage, value_target) -> dict:
        if self.normalize and advantage.numel() > 1:
            advantage = (advantage - advantage.mean()) / advantage.std().clamp_min(torch.finfo(torch.float).resolution)
        loc, scale = self.scale(self.actor_mlp(z))
        density = -((u - loc) ** 2) / (2 * scale ** 2) - scale.log() - self.HALF_LOG_2PI
        log_prob = density.sum(-1) - jacobian
        log_weight = (log_prob - old_log_prob).unsqueeze(-1)
        clipped = log_weight.clamp(*self.bounds)
        gain = torch.minimum(log_weight.exp() * advantage, clipped.exp() * advantage)
        value = self.critic_mlp(z)
        critic = torch.nn.functional.smooth_l1_loss(value_target, value, reduction="none")
        with torch.no_grad():
            kl = (old_log_prob - log_prob).mean()
            clip_fraction = (clipped != log_weight).to(log_weight.dtype).mean()
        return {"loss_objective": -gain.mean(), "loss_critic": self.critic_coeff * critic.mean(),
                "kl_approx": kl, "clip_fraction": clip_fraction}


class CompiledLoss:
    """``LeanClipLoss``'s forward and backward compiled into one graph (``torch.compile``, inductor's
    C++ kernels): the per-operation dispatch that is most of a small network's minibatch step goes.
    A run compiles it at its first minibatch (about 20 s, a second or two from inductor's on-disk
    cache); where this machine cannot compile (no C++ compiler), one warning and the eager loss,
    the same numbers."""

    def __init__(self, loss: LeanClipLoss) -> None:
        self.loss, self._fn = loss, None
        self.tensors = loss.tensors

    def __call__(self, *minibatch) -> dict:
        if self._fn is None:
            import torch._inductor.config as inductor

            inductor.compile_threads = 1  # compiled in this process: no pool of compile workers outliving the run
            self._fn = torch.compile(self.loss.__call__, dynamic=False)  # a fixed minibatch: one graph, no guards on sizes
        if self._fn is False:
            return self.loss(*minibatch)
        try:
            return self._fn(*minibatch)
        except Exception as err:  # torch._dynamo's or inductor's: the loss itself is the eager one's
            first = str(err).strip().splitlines()
            log.warning("optimiser.compile: the loss could not be compiled here (%s: %s); going on with the eager "
                        "loss (the same numbers, slower)", type(err).__name__, first[0] if first else "")
            self._fn = False
            return self.loss(*minibatch)


class _Watchdog:
    """Watches a multi-worker collector's processes (``procs``) once a second: if one has ended,
    the main thread is interrupted (SIGUSR1, whose handler raises ``_WorkerLost``), which breaks a
    read TorchRL would otherwise block in for ever (it checks its workers in some waits, not all:
    a worker killed at the wrong moment hung the run). Main thread only; nothing for one worker."""

    def __init__(self, collector) -> None:
        self.procs = list(getattr(collector, "procs", None) or [])
        self._done = threading.Event()
        self._old = None
        self.lost = ""

    def __enter__(self) -> "_Watchdog":
        if self.procs and threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGUSR1, self._raise)
            main = threading.main_thread().ident
            threading.Thread(target=self._watch, args=(main,), daemon=True, name="collector-watchdog").start()
        return self

    def _raise(self, signum, frame) -> None:
        if not self._done.is_set():
            raise _WorkerLost(self.lost)

    def _watch(self, main: int) -> None:
        while not self._done.wait(1.0):
            ended = [p for p in self.procs if not p.is_alive()]
            if ended:
                self.lost = f"worker process {ended[0].pid} ended with exit code {ended[0].exitcode}"
                signal.pthread_kill(main, signal.SIGUSR1)
                return

    def stop(self) -> None:
        """Before the collector is shut down (its workers then end on purpose)."""
        self._done.set()

    def __exit__(self, *exc) -> None:
        self._done.set()
        if self._old is not None:
            signal.signal(signal.SIGUSR1, self._old)


class _StopRequest:
    """SIGINT and SIGTERM ask the run to stop after the iteration under way (``made``); the second
    one raises ``KeyboardInterrupt`` at once. In the main thread only (signals are its)."""

    def __init__(self) -> None:
        self.made = False
        self._old: dict = {}

    def _handle(self, signum, frame) -> None:
        if self.made:
            raise KeyboardInterrupt
        self.made = True
        log.warning("stopping after this iteration (a checkpoint is written); again to stop at once")

    def __enter__(self) -> "_StopRequest":
        if threading.current_thread() is threading.main_thread():
            self._old = {sig: signal.signal(sig, self._handle) for sig in (signal.SIGINT, signal.SIGTERM)}
        return self

    def __exit__(self, *exc) -> None:
        for sig, handler in self._old.items():
            signal.signal(sig, handler)


def _eval_value(row: dict) -> float:
    """Which evaluated policy is best: the success rate, then the fitness (a kick: its fitness)."""
    fit = row["return_mean"] if row["return_mean"] is not None and math.isfinite(row["return_mean"]) else -1e9
    return (row["success_rate"] or 0.0) * 1e3 + fit


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.3f}"


def _append_csv(path: Path, keys: tuple[str, ...], row: dict) -> None:
    new = not path.exists()
    if not new:  # a file begun by an older nao-lab with fewer columns: rewritten with them all
        with open(path, newline="") as f:
            header = next(csv.reader(f), [])
        if tuple(header) != keys:
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
            with open(path, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
                w.writeheader()
                w.writerows(rows)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        if new:
            w.writeheader()
        w.writerow({k: ("" if row.get(k) is None else row[k]) for k in keys})


def _truncate_csv(path: Path, iteration: int) -> None:
    """Keep a resumed run's CSV rows up to its checkpoint's iteration (later ones are re-made)."""
    if not path.exists():
        return
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
        keys = rows[0].keys() if rows else None
    if keys is None:
        return
    kept = [r for r in rows if int(r["iteration"]) <= iteration]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(keys))
        w.writeheader()
        w.writerows(kept)
