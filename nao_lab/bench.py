"""``make bench``: control cycles per second per core, reset cost, memory, physical soundness.

Measured for each ``sim`` preset (conf/sim/*.yaml) and two workloads (a standing robot
holding the bent-knee stance, and sine targets on every joint):
  (a) raw: the minimal control loop on the bare pybullet world (set motor speeds, step,
      read joint states), i.e. the engine with this model and these settings;
  (b) env: the same through ``NaoEnv.step`` with the self-collision referee on;
  (c) two workers: (b) in two processes at once, total cycles/s.
Soundness (faithful to "physically sound"): 10 s standing in the zero pose stays upright
(head above 0.5 m), no joint faster than its speed limit (5% slack), ground penetration
below 5 mm. A sweep over time step, solver iterations and drag shows what each costs.
PPO (``bench_ppo``): the collector's frames/s against the raw policy environment's cycles/s
with the same worker count, the network's forward pass, an update's time (TorchRL's loss, the lean
loss, the lean loss compiled), the trainer's own frames/s (``PpoRun.run``), a training's memory.
Writes ``bench/results.json`` (fields in the README) and prints a table.
"""

from __future__ import annotations

import argparse
import csv
import json
import logging
import multiprocessing as mp
import os
import statistics
import subprocess
import tempfile
import time
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
import psutil
from tabulate import tabulate

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.neural import to_targets
from nao_lab.optimisers.evaluator import EvalJob, ProcessEvaluator, WorldSpec
from nao_lab.optimisers.ray_evaluator import RayEvaluator
from nao_lab.paths import ROOT
from nao_lab.recorders.rerun import EpisodeRecorder
from nao_lab.rewards.getup import GetUpRewardSettings
from nao_lab.robot.league_robots import read_league_robot
from nao_lab.settings import conf_keys
from nao_lab.sim import league_play
from nao_lab.sim.league_link import WORLD_PROGRAM, InProcessLink, Layout, LeanLink, ServerLink, league_python
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks import policy_env
from nao_lab.tasks.getup import AHEAD, GetUpSettings
from nao_lab.config import preset
from nao_lab.robot import facts as F
from nao_lab.plain_files import read_json
from nao_lab.records import write_json
from nao_lab.envs.nao_env import NaoEnv
from nao_lab.sim.poses import named_joint_angles
from nao_lab.sim.referee import RefereeSettings

log = logging.getLogger("nao_lab.bench")
WORKLOADS = ("standing", "sine")
SINE_AMPLITUDE = 6.0  # deg around the bent-knee stance (at 8 the squatting robot tips over now and then)
SINE_FREQUENCY = 1.0  # Hz
# Added to the bent-knee stance for both workloads (deg): arms out, elbows and hips off their
# range ends (a sine there is half clipped away), feet apart, so that
# the mirrored swings neither cross the legs nor sweep the forearms through the thighs.
# Without it the referee judged a robot fouling in 70% of the cycles and frozen in a third.
STANCE_OFFSET = {"laj2": 20.0, "raj2": -20.0, "laj4": -20.0, "raj4": 20.0, "llj1": -6.0, "rlj1": -6.0, "llj2": 4.0, "rlj2": -4.0, "llj6": -4.0, "rlj6": 4.0}


def sine_phases(robot, names) -> tuple[np.ndarray, np.ndarray]:
    """Per joint (phase, gain) of the sine workload: every joint moves, the robot stays up.

    Left/right partners move as mirror images; hip pitch, knee and ankle pitch move together
    as a squat (+1, -2, +1: the torso stays upright; a knee swinging alone tips the robot
    over); hip and ankle roll sway; every other pair has its own phase. The motion is
    foul-free (tests/test_bench.py), so the referee's cost is that of an ordinary cycle.
    """
    squat = {"lj3": 1.0, "lj4": -2.0, "lj5": 1.0}
    # hip and ankle roll sway: both legs lean the same way (same sign on both sides), the
    # ankles counter the hips so the feet stay flat; mirrored they would cross the legs
    sway = {"lj2": 1.0, "lj6": -1.0}
    keys = sorted({min(m, robot.mirror[m][0]) for m in names})
    phase, gain = [], []
    for n in names:
        other, s = robot.mirror[n]
        key = min(n, other)
        side = s if n != key else 1.0
        if n[1:] in squat:
            phase.append(0.0)
            gain.append(squat[n[1:]] * side)
        elif n[1:] in sway:
            phase.append(0.9 * (1 + keys.index("llj2")))
            gain.append(sway[n[1:]])
        else:
            phase.append(0.9 * (1 + keys.index(key)))
            gain.append(side)
    return np.array(phase), np.array(gain)


def _targets(workload: str, k: int, base: np.ndarray, phase: np.ndarray, sign: np.ndarray) -> np.ndarray:
    """Target angles (units of ``base``) of cycle k; the sine amplitude is in degrees."""
    if workload == "standing":
        return base
    return base + sign * SINE_AMPLITUDE * np.sin(2 * np.pi * SINE_FREQUENCY * k * F.CYCLE + phase)  # sign: gain


def _env_and_actions(settings, workload: str, cycles: int):
    env = NaoEnv(sim=settings, referee=RefereeSettings(), start_pose="standing_bent_knees")
    robot = env.robot
    idx = [robot.joint_names.index(n) for n in env.action_joints]
    base = np.degrees(named_joint_angles(robot, "bent_knees"))[idx]
    base = base + np.array([STANCE_OFFSET.get(n, 0.0) for n in env.action_joints])
    phase, gain = sine_phases(robot, env.action_joints)
    lo, hi = env.action_space.low, env.action_space.high
    return env, [np.clip(_targets(workload, k, base, phase, gain), lo, hi) for k in range(cycles)]


def _recorded_speeds(settings, workload: str, cycles: int) -> list[np.ndarray]:
    """The speed commands the environment sends the backend for this workload, from reset."""
    env, actions = _env_and_actions(settings, workload, cycles)
    env.reset(seed=0)
    backend = env.sim.backend
    sent: list[np.ndarray] = []
    original = backend.set_joint_speeds
    backend.set_joint_speeds = lambda speeds: (sent.append(np.array(speeds)), original(speeds))
    for a in actions:
        env.step(a)
    env.close()
    return sent[-cycles:]


class _Workload:
    """Steps an environment through a workload's actions; a fall resets the episode and the
    motion starts over (counted, logged by the caller)."""

    def __init__(self, env, actions) -> None:
        self.env, self.actions, self.falls, self._start = env, actions, 0, 0
        env.reset(seed=0)

    def steps(self, k0: int, k1: int) -> None:
        env = self.env
        for k in range(k0, k1):
            _, _, terminated, _, info = env.step(self.actions[k - self._start])
            if terminated or info["head_height"] < 0.3:
                self.falls += 1
                self._start = k + 1
                env.reset(seed=0)


def _log_falls(workload: str, falls: int) -> None:
    if falls:
        log.warning("the %s workload fell %d times (each fall resets the episode)", workload, falls)


def bench_raw_and_env(settings, workload: str, cycles: int, chunk: int = 50) -> tuple[float, float]:
    """(a) and (b), measured in alternating chunks of ``chunk`` cycles in two worlds of this
    process, so that the machine's slow spells (seconds long, +-10%) fall on both alike.

    (a) raw: the bare engine replaying the environment's speed commands for this workload from
    the same start, through the backend's two engine calls a cycle, ``set_joint_speeds`` (the
    preset's motor mode) and ``step_cycle`` (its drag and grip, one ``stepSimulation``): the
    physics with the chosen settings and nothing of the environment (no delay, clamp, sensors,
    referee or observation). (b) env: ``NaoEnv.step`` on the same workload with the referee
    judging every cycle (freeze penalty); a fall resets the episode (logged)."""
    sent = _recorded_speeds(settings, workload, cycles)
    raw_env, _ = _env_and_actions(settings, workload, 1)
    raw_env.reset(seed=0)
    backend = raw_env.sim.backend
    set_speeds, step = backend.set_joint_speeds, backend.step_cycle
    run = _Workload(*_env_and_actions(settings, workload, cycles))
    t_raw = t_env = 0.0
    for c0 in range(0, cycles, chunk):
        c1 = min(cycles, c0 + chunk)
        t0 = time.perf_counter()
        for speeds in sent[c0:c1]:
            set_speeds(speeds)
            step()
        t1 = time.perf_counter()
        run.steps(c0, c1)
        t2 = time.perf_counter()
        t_raw += t1 - t0
        t_env += t2 - t1
    raw_env.close()
    run.env.close()
    _log_falls(workload, run.falls)
    return cycles / t_raw, cycles / t_env


def bench_env(settings, workload: str, cycles: int) -> float:
    """(b) alone: cycles/s through ``NaoEnv.step`` with the referee on (two workers, the sweep)."""
    run = _Workload(*_env_and_actions(settings, workload, cycles))
    t0 = time.perf_counter()
    run.steps(0, cycles)
    rate = cycles / (time.perf_counter() - t0)
    run.env.close()
    _log_falls(workload, run.falls)
    return rate


def _worker(args) -> float:
    settings, workload, cycles, barrier = args
    bench_env(settings, workload, 200)  # imports, compiled kernels and snapshots warm
    barrier.wait()  # both workers step at the same time
    return bench_env(settings, workload, cycles)


def bench_workers(settings, workload: str, cycles: int, workers: int) -> float:
    """Total cycles/s of ``workers`` processes each running (b) at the same time."""
    ctx = mp.get_context("spawn")
    with ctx.Manager() as manager:
        barrier = manager.Barrier(workers)
        with ctx.Pool(workers) as pool:
            rates = pool.map(_worker, [(settings, workload, cycles, barrier)] * workers)
    return float(sum(rates))


def bench_two_workers(settings, workload: str, cycles: int) -> tuple[float, float]:
    """(c): (one worker process, two at once) total cycles/s, measured back to back the same
    way (a spawned process, warmed up), so their ratio compares like with like."""
    return bench_workers(settings, workload, cycles, 1), bench_workers(settings, workload, cycles, 2)


def bench_reset(settings, resets: int = 200) -> float:
    """Seconds per ``reset`` once the start pose's snapshot exists."""
    env = NaoEnv(sim=settings, start_pose="fall_back")
    env.reset(seed=0)
    t0 = time.perf_counter()
    for k in range(resets):
        env.reset(seed=k)
    per = (time.perf_counter() - t0) / resets
    env.close()
    return per


def bench_memory(settings, worlds: int = 6) -> float:
    """MB of resident memory each additional world costs (after its first episode)."""
    proc = psutil.Process(os.getpid())
    first = NaoEnv(sim=settings)
    first.reset(seed=0)
    before = proc.memory_info().rss
    envs = []
    for _ in range(worlds):
        env = NaoEnv(sim=settings)
        env.reset(seed=0)
        env.step(env.action_space.sample())
        envs.append(env)
    per = (proc.memory_info().rss - before) / worlds / 2**20
    for env in envs + [first]:
        env.close()
    return per


def soundness(settings) -> dict:
    """Stand 10 s in the zero pose: upright, no joint over its limit, penetration under 5 mm."""
    env = NaoEnv(sim=settings, start_pose="standing_zero")
    env.reset(seed=0)
    limit = np.array([j.max_speed for j in env.robot.joints])
    zero = np.zeros(env.action_space.shape)
    worst_speed, lowest = 0.0, 0.0
    for _ in range(500):
        _, _, terminated, _, info = env.step(zero)
        raw = env.sim.last.raw
        worst_speed = max(worst_speed, float(np.max(np.abs(raw.qd) / limit)))
        lowest = min(lowest, raw.min_ground_z)
        if terminated:
            break
    env.close()
    upright = info["head_height"] > 0.5
    return {"head_height_after_10s": info["head_height"], "max_joint_speed_over_limit": worst_speed,
            "ground_penetration_mm": -1000 * lowest,
            "sound": bool(upright and worst_speed <= 1.05 and -lowest < 0.005 and not info["sim_failed"])}


REPEATS = 5  # each speed is the median of this many runs: the machine is noisy (+-10% run to run)


class _Keep:
    """A recorder that keeps every record (the cost of building them, nothing else)."""

    def __init__(self) -> None:
        self.records: list = []

    def on_reset(self, r) -> None:
        self.records = [r]

    def after_step(self, r) -> None:
        self.records.append(r)

    def on_episode_end(self, r) -> None:
        pass


def bench_recording(settings, cycles: int) -> dict:
    """env cycles/s (sine) with no recorder (what every optimisation runs), with a recorder keeping
    each cycle's record, and with Rerun's recorder (a memory recording, sent at the episode's end)."""
    import rerun as rr  # its 0.5 s of import only for this benchmark

    def rate(subscribe) -> float:
        run = _Workload(*_env_and_actions(settings, "sine", cycles))
        recorder = subscribe(run.env)
        if recorder is not None:
            run.env.hooks.subscribe(recorder)
            run.env.reset(seed=0)
        t0 = time.perf_counter()
        run.steps(0, cycles)
        run.env.end_episode()  # Rerun sends the episode here: its cost is counted
        elapsed = time.perf_counter() - t0
        run.env.close()
        return cycles / elapsed

    kept = []  # the memory recordings, held so that their data is kept (as a file's would be)

    def rerun_recorder(env):
        rec = rr.RecordingStream("nao-lab-bench")
        kept.append(rec.memory_recording())
        return EpisodeRecorder(rec, env.robot, "bench")

    out = {}
    for name, subscribe in (("off", lambda env: None), ("records", lambda env: _Keep()), ("rerun", rerun_recorder)):
        out[f"{name}_cycles_per_s"] = float(np.median([rate(subscribe) for _ in range(REPEATS)]))
    return out


def bench_evaluators(generation: int = 32, repeats: int = 3) -> dict:
    """Episodes/s of a generation's evaluation (``generation`` noisy get-up trials of the committed
    get-up, the default run's world) for the process pool and for Ray actors, on 1 and 2 workers;
    the seconds per generation, and Ray's overhead over the pool (its extra time / the pool's)."""
    spec = WorldSpec(0, preset("sim", "pybullet"), RefereeSettings(),
                     ServerSettings(**conf_keys("noise/evaluation")),
                     GetUpSettings())
    behaviour = xml_io.load(ROOT / "experiments" / "getup" / "best_getup_a.xml")
    jobs = [EvalJob(behaviour, seed=k) for k in range(generation)]
    out: dict = {"episodes_per_generation": generation}
    for workers in (1, 2):
        for kind, make in (("pool", lambda w: ProcessEvaluator(spec, w)), ("ray", lambda w: RayEvaluator(spec, w))):
            ev = make(workers)
            try:
                ev.evaluate(jobs[:2 * workers])  # worlds built, kernels compiled
                times = []
                for _ in range(repeats):
                    t0 = time.perf_counter()
                    ev.evaluate(jobs)
                    times.append(time.perf_counter() - t0)
            finally:
                ev.close()
            t = float(np.median(times))
            out[f"{kind}_{workers}"] = {"seconds_per_generation": t, "episodes_per_s": generation / t}
        out[f"ray_overhead_{workers}"] = (out[f"ray_{workers}"]["seconds_per_generation"]
                                          / out[f"pool_{workers}"]["seconds_per_generation"] - 1.0)
    return out


def measure_preset(name: str, cycles: int) -> dict:
    settings = preset("sim", name)
    out = {"preset": name, "settings": asdict(settings)}
    for w in WORKLOADS:
        runs = [bench_raw_and_env(settings, w, cycles) for _ in range(REPEATS)]
        raw = float(np.median([r for r, _ in runs]))
        env = float(np.median([e for _, e in runs]))
        ratio = float(np.median([e / r for r, e in runs]))  # each run's (a) and (b) share its time window
        pairs = [bench_two_workers(settings, w, cycles) for _ in range(REPEATS)]
        two = float(np.median([t for _, t in pairs]))
        scaling = float(np.median([t / o for o, t in pairs]))
        out[w] = {"raw_cycles_per_s": raw, "env_cycles_per_s": env, "env_over_raw": ratio,
                  "two_workers_cycles_per_s": two, "two_over_one": scaling}
    out["recording"] = bench_recording(settings, cycles)
    out["reset_ms"] = 1000 * bench_reset(settings)
    out["memory_mb_per_world"] = bench_memory(settings)
    out.update(soundness(settings))
    return out


SWEEP = {  # per engine preset: what each physics knob costs, and whether the result stays sound
    "pybullet": [
        dict(time_step=0.005, solver_iterations=50, drag="bodies"),
        dict(time_step=0.005, solver_iterations=50, drag="lumped"),
        dict(time_step=0.005, solver_iterations=20, drag="lumped"),
        dict(time_step=0.01, solver_iterations=50, drag="lumped"),
        dict(time_step=0.01, solver_iterations=30, drag="lumped"),
        dict(time_step=0.01, solver_iterations=30, drag="bodies"),
        dict(time_step=0.01, solver_iterations=20, drag="lumped"),
        dict(time_step=0.02, solver_iterations=50, drag="lumped"),
        dict(time_step=0.02, solver_iterations=100, drag="lumped"),
        dict(time_step=0.02, solver_iterations=60, drag="lumped", contact_erp=0.3),
        dict(time_step=0.02, solver_iterations=30, drag="lumped"),
    ],
    "mujoco": [
        dict(time_step=0.02, contacts="ode", drag="bodies"),
        dict(time_step=0.02, contacts="ode", drag="lumped"),
        dict(time_step=0.02, contacts="ode", drag="off"),
        dict(time_step=0.02, contacts="soft", drag="bodies"),
        dict(time_step=0.01, contacts="ode", drag="bodies"),
        dict(time_step=0.005, contacts="ode", drag="bodies"),
        dict(time_step=0.005, contacts="soft", drag="bodies"),
    ],
}
SERVER_CYCLES_PER_S = 2700  # rcssserver3d 0.7.3, sync mode, one agent, this kind of machine (issue 12; another day)


def sweep(cycles: int, presets: list[str]) -> list[dict]:
    rows = []
    for name in presets:
        for change in SWEEP.get(name, []):
            settings = replace(preset("sim", name), **change)
            rate = float(np.median([bench_env(settings, "sine", cycles) for _ in range(REPEATS)]))
            rows.append({"preset": name, "change": change, "env_sine_cycles_per_s": rate, **soundness(settings)})
    return rows


PPO_ENVS = 16  # worlds per collector worker (optimiser.envs_per_worker of the experiments)
PPO_LOOP_ITERATIONS = 12  # the trainer's own run: 12 batches of 2,048 frames (the first, which compiles, not counted)


def _ppo_spec():
    return WorldSpec(0, preset("sim", "mujoco"), preset("referee", "penetration"), ServerSettings(),
                     GetUpSettings(fall="either"), GetUpRewardSettings(name="getup_height"), True)


def _raw_policy_env(args) -> float:
    """Cycles/s of the policy's environment alone, stepped with actions drawn as the untrained
    policy draws them (tanh of a Normal of std exp(-0.5)), resetting when an episode ends."""
    cycles, barrier = args
    env = policy_env(_ppo_spec())
    rng = np.random.default_rng(0)
    lo, hi = env.action_space.low.astype(float), env.action_space.high.astype(float)

    def run(n: int) -> float:
        env.reset(seed=0)
        t0 = time.perf_counter()
        for _ in range(n):
            _, _, te, tr, _ = env.step(to_targets(np.tanh(rng.normal(0.0, 0.607, len(lo))), lo, hi))
            if te or tr:
                env.reset(seed=int(rng.integers(2 ** 31)))
        return n / (time.perf_counter() - t0)

    run(200)
    if barrier is not None:
        barrier.wait()
    rate = run(cycles)
    env.close()
    return rate


def _ppo_loop(o, workers: int) -> float:
    """Frames per second of ``PpoRun.run`` on the bench's get-up, from its second iteration on."""
    from nao_lab.optimisers.ppo import PpoRun

    o = replace(o, eval_every=10**9, checkpoint_every=10**9, logger="none", summary_trials=0)
    with tempfile.TemporaryDirectory() as out:  # its checkpoint and plots are not the bench's results
        PpoRun(o, _ppo_spec(), _ppo_spec(), Path(out), "", workers, "get-up").run()
        with open(Path(out) / "progress.csv") as f:
            rows = list(csv.DictReader(f))
    first, last = rows[0], rows[-1]
    return (float(last["frames"]) - float(first["frames"])) / (float(last["wall_time"]) - float(first["wall_time"]))


def bench_ppo(cycles: int = 16384) -> dict:
    """The PPO pipeline on the get-up (MuJoCo, either side, eq. 5.8), one and two workers."""
    from nao_lab.optimisers.ppo import PpoRun, PpoSettings

    out: dict = {"envs_per_worker": PPO_ENVS, "engine": "mujoco", "task": "getup (fall=either, reward=getup_height)"}
    ctx = mp.get_context("spawn")
    for w in (1, 2):
        with ctx.Manager() as manager:
            barrier = manager.Barrier(w)
            with ctx.Pool(w) as pool:
                raw = float(sum(pool.map(_raw_policy_env, [(cycles, barrier)] * w)))
        o = PpoSettings(workers=w, envs_per_worker=PPO_ENVS)
        run = PpoRun(o, _ppo_spec(), _ppo_spec(), ROOT / "bench" / "ppo_run", "", w, "get-up")
        peak, rates = 0, {}
        # one process: TorchRL's Collector, then nao-lab's LeanCollector (the same batches); several: TorchRL's
        for kind in ("torchrl", "lean") if w == 1 else ("torchrl",):
            run.collector_kind = kind
            collector = run._collector(0)
            batches = iter(collector)
            next(batches)  # workers started, worlds built
            t0, frames = time.perf_counter(), 0
            while frames < cycles:
                frames += next(batches).numel()
                procs = [psutil.Process()] + psutil.Process().children(recursive=True)
                peak = max(peak, sum(p.memory_info().rss for p in procs if p.is_running()))
            rates[kind] = frames / (time.perf_counter() - t0)
            batch = next(batches)
            collector.shutdown()
        rate = rates[run.collector_kind]
        # the update side by side on the same batch: TorchRL's ClipPPOLoss, the lean loss (the same numbers
        # on plain tensors, tests/optimisers/test_ppo_speed.py) and the lean loss compiled (optimiser.compile,
        # the default); each the median of three after one unmeasured update (the compiled one compiles there)
        updates = {}
        for kind in ("torchrl", "lean", "compiled"):
            run.update_kind = kind
            run._update(batch.clone())
            times = []
            for _ in range(3):
                t0 = time.perf_counter()
                run._update(batch.clone())
                times.append(time.perf_counter() - t0)
            updates[kind] = float(np.median(times))
        update = updates["compiled"]
        obs = batch["observation"].reshape(-1, batch["observation"].shape[-1])
        sampler = run.sampler
        from tensordict import TensorDict

        one = TensorDict({"observation": obs[:PPO_ENVS]}, [PPO_ENVS])
        t0 = time.perf_counter()
        for _ in range(500):
            sampler(one.clone(False))
        forward = (time.perf_counter() - t0) / 500
        out[f"workers_{w}"] = {
            "raw_env_cycles_per_s": raw, "collector_frames_per_s": rate, "collector_over_raw": rate / raw,
            "collector_frames_per_s_torchrl": rates["torchrl"],
            "forward_ms_per_step": 1e3 * forward, "update_s_per_batch": update,
            "training_frames_per_s": o.frames_per_batch / (o.frames_per_batch / rate + update),
            "update_s_per_batch_torchrl": updates["torchrl"],
            "training_frames_per_s_torchrl": o.frames_per_batch / (o.frames_per_batch / rate + updates["torchrl"]),
            "update_s_per_batch_lean": updates["lean"],
            "training_frames_per_s_lean": o.frames_per_batch / (o.frames_per_batch / rate + updates["lean"]),
            "training_over_raw": o.frames_per_batch / (o.frames_per_batch / rate + update) / raw,
            "memory_mb": peak / 2 ** 20}
        # and the trainer itself (PpoRun.run: collect, GAE, update, weights to the workers, the progress row),
        # its frames over its wall time after the first iteration (the one that compiles)
        loop = _ppo_loop(replace(o, total_frames=PPO_LOOP_ITERATIONS * o.frames_per_batch), w)
        out[f"workers_{w}"].update(training_loop_frames_per_s=loop, training_loop_over_raw=loop / raw)
        log.info("ppo, %d worker(s): raw env %.0f c/s, collector %.0f frames/s (%.0f%%), forward %.2f ms a step of %d "
                 "worlds, update %.2f s a batch of %d (TorchRL's loss: %.2f s, lean eager %.2f s), the trainer %.0f "
                 "frames/s (%.0f%% of raw), memory %.0f MB", w, raw, rate, 100 * rate / raw, 1e3 * forward, PPO_ENVS,
                 update, o.frames_per_batch, updates["torchrl"], updates["lean"], loop, 100 * loop / raw, peak / 2 ** 20)
    return out


def bench_league(cycles: int = 2000) -> dict:
    """The league's 2026 world with one T1 standing, side by side: MuJoCo's bare ``mj_step`` on the
    compiled model (the limit), rcsssmj's own loop and the lean one in the league's interpreter
    (``league_world``), each through nao-lab's pipe (``InProcessLink``, ``LeanLink``), and the
    real ``rcssservermj`` in sync mode (``ServerLink``). Medians of three runs for the links."""
    spec = read_league_robot("T1")
    layout = Layout.of(spec)
    zero = league_play.stance(spec, layout, "zero")  # every joint held at 0 by the stand's PD gains
    stand, place = layout.commands(zero), league_play.placement(spec)
    run = subprocess.run([str(league_python()), str(WORLD_PROGRAM), "--bench", str(cycles), stand.decode(),
                          place.decode()], capture_output=True, text=True, check=True)
    inside = json.loads(run.stdout.strip().splitlines()[-1])

    memory: dict[str, list[float]] = {"in_process": [], "lean": [], "server": []}

    def through(kind: str, link, command) -> float:
        with link:
            link.perceive()
            link.monitor(place)
            link.act(command)
            link.perceive()
            link.act(command)
            start = time.perf_counter()
            for _ in range(cycles):
                link.perceive()
                link.act(command)
            rate = cycles / (time.perf_counter() - start)
            # the world's own process (the child, or the server), resident, after the run
            memory[kind].append(psutil.Process(link.pids[0]).memory_info().rss / 2**20)
            return rate

    def ahead(link, command) -> float:  # the lean world, AHEAD cycles an exchange (a slot task's lookahead)
        with link:
            link.perceive()
            link.monitor(place)
            link.act(command)
            link.perceive()
            batch = np.repeat(np.asarray(command, float)[None], AHEAD, axis=0)
            start = time.perf_counter()
            for _ in range(cycles // AHEAD):
                link.act_many(batch)
            return (cycles // AHEAD) * AHEAD / (time.perf_counter() - start)

    out = {"robot": "T1", "mujoco": inside["mujoco"], "cycles": cycles, "standing": inside["standing"],
           "bare_mj_step_cycles_per_s": inside["bare_mj_step_cycles_per_s"],
           "in_process_loop_cycles_per_s": inside["loop_cycles_per_s"],
           "lean_loop_cycles_per_s": inside["lean_loop_cycles_per_s"]}
    # the links in turn, three rounds, medians: this machine's speed drifts by a quarter within minutes,
    # and one link's three runs after another's would carry that drift into their ratio
    rounds: dict[str, list[float]] = {}
    for _ in range(3):
        for key, run in (("in_process_link", lambda: through("in_process", InProcessLink(), stand)),
                         ("lean_link", lambda: through("lean", LeanLink("T1"), zero)),
                         ("lean_ahead", lambda: ahead(LeanLink("T1"), zero)),
                         ("server", lambda: through("server", ServerLink(), stand))):
            rounds.setdefault(key, []).append(run())
    out.update({f"{key}_cycles_per_s": statistics.median(rates) for key, rates in rounds.items()})
    for kind, mb in memory.items():
        out[f"{kind}_memory_mb"] = statistics.median(mb)
    out["lean_over_bare"] = out["lean_link_cycles_per_s"] / out["bare_mj_step_cycles_per_s"]
    out["lean_over_server"] = out["lean_link_cycles_per_s"] / out["server_cycles_per_s"]
    out["lean_ahead_over_bare"] = out["lean_ahead_cycles_per_s"] / out["bare_mj_step_cycles_per_s"]
    return out


def table(results: dict) -> str:
    """The results as plain-text tables (tabulate), one per benchmark."""
    rows = []
    notes = []
    for p in results["presets"]:
        for w in WORKLOADS:
            r = p[w]
            rows.append([p["preset"], w, r["raw_cycles_per_s"], r["env_cycles_per_s"], r["env_over_raw"],
                         r["two_workers_cycles_per_s"], r["two_over_one"]])
        notes.append(f"{p['preset']}: reset {p['reset_ms']:.2f} ms, memory {p['memory_mb_per_world']:.1f} MB/world, "
                     f"stand 10 s: head {p['head_height_after_10s']:.3f} m, joint speed {p['max_joint_speed_over_limit']:.2f} x limit, "
                     f"penetration {p['ground_penetration_mm']:.1f} mm, sound {p['sound']}")
        rec = p.get("recording")
        if rec:
            notes.append(f"{p['preset']}: recording (sine, env c/s): off {rec['off_cycles_per_s']:.0f}, records kept "
                         f"{rec['records_cycles_per_s']:.0f}, Rerun {rec['rerun_cycles_per_s']:.0f}")
    parts = [tabulate(rows, ["preset", "workload", "raw c/s", "env c/s", "env/raw", "2 workers", "x1 worker"],
                      floatfmt=("", "", ".0f", ".0f", ".2f", ".0f", ".2f")), *notes,
             f"(the league's server, rcssserver3d 0.7.3 in sync mode: about {SERVER_CYCLES_PER_S} cycles/s on this kind of machine)"]
    ev = results.get("evaluators")
    if ev:
        rows = [[w, ev[f"pool_{w}"]["seconds_per_generation"], ev[f"pool_{w}"]["episodes_per_s"],
                 ev[f"ray_{w}"]["seconds_per_generation"], ev[f"ray_{w}"]["episodes_per_s"], 100 * ev[f"ray_overhead_{w}"]]
                for w in (1, 2)]
        parts += ["", f"evaluators: a generation of {ev['episodes_per_generation']} noisy get-up episodes (pybullet)",
                  tabulate(rows, ["workers", "pool s/gen", "pool ep/s", "ray s/gen", "ray ep/s", "ray overhead %"],
                           floatfmt=("", ".2f", ".1f", ".2f", ".1f", "+.1f"))]
    ppo = results.get("ppo")
    if ppo:
        keys = ["raw_env_cycles_per_s", "collector_frames_per_s_torchrl", "collector_frames_per_s", "collector_over_raw",
                "forward_ms_per_step",
                "update_s_per_batch_torchrl", "training_frames_per_s_torchrl", "update_s_per_batch_lean",
                "update_s_per_batch", "training_frames_per_s", "training_over_raw", "training_loop_frames_per_s",
                "training_loop_over_raw", "memory_mb"]
        rows = [[w, *(ppo[f"workers_{w}"].get(k, float("nan")) for k in keys)] for w in (1, 2)]
        parts += ["", f"PPO training ({ppo['task']}, {ppo['engine']}, {ppo['envs_per_worker']} worlds a worker; the update "
                      "with TorchRL's ClipPPOLoss, the lean loss and the lean loss compiled (the default), on the same "
                      "batch; one process's collector TorchRL's and nao-lab's lean one (the default); then the trainer itself)",
                  tabulate(rows, ["workers", "raw env c/s", "collector f/s (TorchRL)", "collector f/s", "collector/raw",
                                  "forward ms",
                                  "update s (TorchRL)", "training f/s (TorchRL)", "update s (lean)", "update s (compiled)",
                                  "training f/s", "training/raw", "trainer f/s", "trainer/raw", "memory MB"],
                           floatfmt=("", ".0f", ".0f", ".0f", ".2f", ".2f", ".2f", ".0f", ".2f", ".2f", ".0f", ".2f",
                                     ".0f", ".2f", ".0f"))]
    lg = results.get("league")
    if lg:
        rows = [["MuJoCo mj_step, 4 substeps (the limit)", lg["bare_mj_step_cycles_per_s"]],
                ["lean world, in the league's interpreter", lg["lean_loop_cycles_per_s"]],
                ["lean world through nao-lab's pipe (LeanLink)", lg["lean_link_cycles_per_s"]],
                [f"the same, {AHEAD} cycles an exchange (a slot task's lookahead)", lg.get("lean_ahead_cycles_per_s", float("nan"))],
                ["rcsssmj's loop, in the league's interpreter", lg["in_process_loop_cycles_per_s"]],
                ["rcsssmj's loop through nao-lab's pipe (InProcessLink)", lg["in_process_link_cycles_per_s"]],
                ["rcssservermj --sync, one agent (ServerLink)", lg["server_cycles_per_s"]]]
        parts += ["", f"the league's 2026 world, one {lg['robot']} standing (MuJoCo {lg['mujoco']}, one core each)",
                  tabulate(rows, ["world", "cycles/s"], floatfmt=("", ".0f")),
                  f"lean through the pipe: {lg['lean_over_bare']:.2f} x bare mj_step "
                  f"({lg.get('lean_ahead_over_bare', float('nan')):.2f} x stepped ahead), {lg['lean_over_server']:.1f} x the server",
                  f"memory per world (its process, resident): lean {lg.get('lean_memory_mb', float('nan')):.0f} MB, "
                  f"rcsssmj's loop {lg.get('in_process_memory_mb', float('nan')):.0f} MB, "
                  f"the server {lg.get('server_memory_mb', float('nan')):.0f} MB"]
    if results.get("sweep"):
        rows = [[r["preset"], " ".join(f"{k}={v}" for k, v in r["change"].items()), r["env_sine_cycles_per_s"],
                 r["head_height_after_10s"], r["max_joint_speed_over_limit"], r["ground_penetration_mm"], r["sound"]]
                for r in results["sweep"]]
        parts += ["", tabulate(rows, ["preset", "change", "env sine c/s", "head 10 s", "speed/limit", "pen mm", "sound"],
                               floatfmt=("", "", ".0f", ".3f", ".2f", ".1f", ""))]
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", type=int, default=2000, help="cycles per measurement")
    parser.add_argument("--presets", nargs="+", default=["pybullet", "pybullet_fast", "mujoco"])
    parser.add_argument("--no-sweep", action="store_true", help="skip the settings sweep")
    parser.add_argument("--no-evaluators", action="store_true", help="skip the pool-vs-Ray evaluation benchmark")
    parser.add_argument("--no-ppo", action="store_true", help="skip the PPO collector benchmark")
    parser.add_argument("--only-ppo", action="store_true", help="only the PPO collector benchmark (merged into --out)")
    parser.add_argument("--no-league", action="store_true", help="skip the league 2026 world benchmark")
    parser.add_argument("--only-league", action="store_true", help="only the league 2026 benchmark (merged into --out)")
    parser.add_argument("--out", default=str(ROOT / "bench" / "results.json"))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    if args.only_ppo or args.only_league:  # refresh one benchmark's figures in an existing results file
        path = Path(args.out)
        results = read_json(path, "--only-ppo" if args.only_ppo else "--only-league") if path.exists() else {"presets": []}
        if args.only_ppo:
            results["ppo"] = bench_ppo()
        if args.only_league:
            results["league"] = bench_league()
        _write(results, path)
        return
    results = {"machine": {"cpus": os.cpu_count(), "python": os.sys.version.split()[0]},
               "cycles_per_measurement": args.cycles,
               "presets": [measure_preset(p, args.cycles) for p in args.presets],
               "server_cycles_per_s": SERVER_CYCLES_PER_S,
               "sweep": [] if args.no_sweep else sweep(args.cycles, args.presets),
               "evaluators": None if args.no_evaluators else bench_evaluators(),
               "ppo": None if args.no_ppo else bench_ppo(),
               "league": None if args.no_league else bench_league()}
    _write(results, Path(args.out))


def _write(results: dict, out: Path) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    write_json(out, results)  # strict JSON: a figure with no finite value is null
    log.info("%s\n\nwritten to %s", table(results), out)


if __name__ == "__main__":
    main()
