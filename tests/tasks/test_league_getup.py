"""The get-up's one definition on a league 2026 robot: the T1 through the same task, encoding,
CMA-ES run and evaluation as a NAO, on the league's world and judged by the league's server."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.slots import Slot, SlotBehaviour
from nao_lab.optimisers.encoding import SlotEncoding
from nao_lab.optimisers.evaluator import EvalJob, ProcessEvaluator, SerialEvaluator, WorldSpec
from nao_lab.robot import robot_of
from nao_lab.sim.league_settings import LeagueWorldSettings
from nao_lab.sim.referee import RefereeSettings
from nao_lab.sim.simulator import ServerSettings
from nao_lab.tasks.getup import GetUpSettings
from tests.conftest import ROOT, cli_run, needs_league_server

pytestmark = needs_league_server

T1 = robot_of("T1")


def test_the_head_is_where_the_mjcf_puts_it_and_turns_with_the_neck():
    q = np.zeros(len(T1.joints))
    # torso -> H1 (0.0625, 0, 0.243) -> H2 (0, 0, 0.06185) -> head-vismarker (0.01, 0, 0.11)
    assert T1.head_offset(q) == pytest.approx([0.0725, 0.0, 0.41485])
    q[T1.joint_names.index("hj2")] = 90.0  # the head pitched 90 deg about y: the marker's (0.01, 0, 0.11) -> (0.11, 0, -0.01)
    assert T1.head_offset(q) == pytest.approx([0.0625 + 0.11, 0.0, 0.243 + 0.06185 - 0.01])
    q[T1.joint_names.index("hj1")] = 90.0  # then turned 90 deg left about z: forward becomes left
    assert T1.head_offset(q) == pytest.approx([0.0625, 0.11, 0.243 + 0.06185 - 0.01])


def test_the_t1_encodes_its_left_joints_and_mirrors_them():
    enc = SlotEncoding(T1, slots=2, symmetric=True)
    left = [j for j in T1.controlled_joints if j[0] == "l"]
    assert enc.dimension == 2 * (len(left) + 1) == 22  # 4 arm and 6 leg joints, and the delta
    b = enc.decode(np.full(enc.dimension, 0.8))
    for joint in left:
        twin, sign = T1.mirror[joint]
        assert b.slots[0].targets[twin] == pytest.approx(sign * b.slots[0].targets[joint])
    assert "hj1" not in b.slots[0].targets and "tj1" not in b.slots[0].targets  # the head is held, the waist kept


def test_a_t1_behaviour_names_its_joints_in_the_file_and_fc_portugals_format_is_refused(tmp_path):
    b = SlotBehaviour((Slot(0.3, {"llj4": 40.0, "rlj4": 40.0}),), recorded={"robot.model": "T1"})
    text = xml_io.dumps(b, T1)
    assert '<move id="llj4" angle="40.0"/>' in text
    assert xml_io.loads(text, T1).slots == b.slots
    with pytest.raises(xml_io.BehaviourFileError, match="numeric format is the NAO's"):
        xml_io.dumps(b, T1, "fcp")
    fcp = '<behavior description="x" auto_head="1"><slot delta="0.2"><move id="6" angle="10"/></slot></behavior>'
    with pytest.raises(xml_io.BehaviourFileError, match="numeric format is the NAO's"):
        xml_io.loads(fcp, T1)


SPEC = WorldSpec("T1", LeagueWorldSettings(), RefereeSettings(), ServerSettings(beam_noise_xy=0.01, beam_noise_angle=2.0,
                                                                                noise_joint=0.2),
                 GetUpSettings(fall="back", timeout=3.0, stand_tolerance=0.05, after_pose="bent_knees"))
SIT_UP = SlotBehaviour((Slot(0.4, {"llj1": -80.0, "rlj1": -80.0, "llj4": 100.0, "rlj4": 100.0}),
                        Slot(0.4, {"laj1": -60.0, "raj1": -60.0})))


def test_a_trial_does_not_depend_on_the_trials_before_it():
    jobs = [EvalJob(SIT_UP, seed) for seed in (5, 6, 5, 7)]
    serial = SerialEvaluator(SPEC)
    try:
        alone = serial.evaluate(jobs)
    finally:
        serial.close()
    assert alone[0] == alone[2]  # the same seed later in the same world: the same trial
    assert alone[0] != alone[1]  # and the noise does differ between seeds
    pool = ProcessEvaluator(SPEC, 2)
    try:
        spread = pool.evaluate(jobs[::-1])[::-1]  # other workers, another order
    finally:
        pool.close()
    assert spread == alone
    assert all(math.isfinite(o.fitness) and not o.sim_failed for o in alone)
    # the T1 lying on its back: its head starts far below the stand it is judged against (~1 m)
    assert all(o.final_height < 0.9 for o in alone)


def test_the_slots_stepped_ahead_in_one_exchange_are_the_trial_stepped_cycle_by_cycle(monkeypatch):
    """The lean world steps a behaviour's slots in one exchange (``NaoEnv.lookahead``): the same
    outcomes as one exchange a cycle, an episode that ends inside them included."""
    from nao_lab.envs.nao_env import NaoEnv

    jobs = [EvalJob(SIT_UP, seed) for seed in (5, 6)]
    short = WorldSpec("T1", SPEC.sim, SPEC.referee, SPEC.server, GetUpSettings(
        fall="back", timeout=0.3, stand_tolerance=0.05, after_pose="bent_knees"))  # ends inside the slots' 0.8 s

    def outcomes(spec):
        ev = SerialEvaluator(spec)
        try:
            return ev.evaluate(jobs)
        finally:
            ev.close()

    ahead, ended = outcomes(SPEC), outcomes(short)
    monkeypatch.setattr(NaoEnv, "lookahead", lambda self, actions: None)
    assert outcomes(SPEC) == ahead and outcomes(short) == ended
    assert ended[0].cycles < SIT_UP.cycles(0.02)


def test_a_behaviours_own_gains_play_its_episode_and_the_next_gets_the_worlds():
    soft = SlotBehaviour(SIT_UP.slots, gains={"kp_legs": 20.0, "kd_legs": 0.5})
    serial = SerialEvaluator(SPEC)
    try:
        fresh, softly, after = serial.evaluate([EvalJob(SIT_UP, 5), EvalJob(soft, 5), EvalJob(SIT_UP, 5)])
    finally:
        serial.close()
    assert softly != fresh  # a tenth of the legs' stiffness: another episode
    assert after == fresh  # and the world's own gains came back for the next behaviour


def test_the_gains_are_searched_after_the_slots_within_their_bounds():
    enc = SlotEncoding(T1, slots=2, symmetric=True, gains={"kp_legs": (100.0, 300.0), "kd_rest": (0.5, 5.0)})
    assert enc.dimension == 22 + 2 and enc.names[-2:] == ["gain.kp_legs", "gain.kd_rest"]
    x = np.full(enc.dimension, 0.25)
    b = enc.decode(x)
    assert b.gains == {"kp_legs": 150.0, "kd_rest": 1.625}
    assert enc.encode(b) == pytest.approx(x)
    # a file's recorded gains (a result searched so, then an init_file) are where a search starts
    from_file = SlotBehaviour(b.slots, recorded={"sim.kp_legs": "250.0"})
    assert enc.encode(from_file)[-2:] == pytest.approx([0.75, 0.5])  # kd_rest not recorded: the middle


def test_the_league_server_starts_a_trial_where_the_lean_world_does():
    """A trial on rcssservermj (sim=league) and on the lean world: the same placement, settle and
    first second of slots, to the sensors' rounding. (Later they drift apart: the server's world
    steps freely until the agent joins, and MuJoCo's warm start carries that into every contact.)"""
    import numpy as np

    from nao_lab.sim.league_sim import LeagueSimulator

    seen = {}
    for world in ("lean", "server"):
        sim = LeagueSimulator(T1, LeagueWorldSettings(world=world), SPEC.server)
        try:
            p = sim.reset("fall_back", np.random.default_rng(3))
            heights = [p.head_pos[2]]
            targets = np.radians(T1.pose_deg("bent_knees"))
            for _ in range(50):
                heights.append(sim.step_targets(targets).head_pos[2])
            seen[world] = (p.q, p.torso_pos, np.array(heights), sim.standing_head_height)
        finally:
            sim.close()
    (q, pos, h, stand), (q2, pos2, h2, stand2) = seen["lean"], seen["server"]
    assert np.abs(q - q2).max() <= 0.011 and np.abs(pos - pos2).max() <= 0.0011  # deg, m: one rounding step
    assert np.abs(h - h2).max() < 0.002 and stand == pytest.approx(stand2, abs=0.002)
    assert 0.9 < stand < 1.1 and h[0] < 0.3  # the T1's head: about 1 m up standing, near the ground lying


TINY = ["optimiser.max_generations=1", "optimiser.popsize=4", "optimiser.summary_trials=1", "optimiser.workers=1",
        "task.timeout=1.0", "task.still_time=0.3"]


def test_a_t1_get_up_is_searched_written_and_judged_on_the_server(tmp_path):
    run = cli_run([f"hydra.run.dir={tmp_path / 'run'}", "robot=t1", "task=getup", "optimiser=cma", *TINY,
                   "+behaviour.gains.kp_legs=[100,150]"])  # the legs' stiffness searched with the slots
    assert run.returncode == 0, run.stderr[-3000:]
    result = tmp_path / "run" / "result.xml"
    recorded = xml_io.recorded(result)
    assert recorded["robot.model"] == "T1" and recorded["sim.engine"] == "league" and recorded["sim.kp_rest"] == "20.0"
    assert 100.0 <= float(recorded["sim.kp_legs"]) <= 150.0  # the result's own, not the world's 200
    assert not (tmp_path / "run" / "result_fcp.xml").exists()  # FC Portugal's format: a NAO's only
    judged = cli_run([f"hydra.run.dir={tmp_path / 'judged'}", "mode=evaluate", "robot=t1", "sim=league",
                      f"behaviour.file={result}", "evaluate.trials=2", "evaluate.workers=1", "task.timeout=1.0"])
    assert judged.returncode == 0, judged.stderr[-3000:]
    figures = json.loads((tmp_path / "judged" / "evaluation.json").read_text())
    assert figures["trials"] == 2 and figures["played_with"]["sim.kp_legs"] == recorded["sim.kp_legs"]


@pytest.mark.parametrize("args, words", [
    (["robot=t1", "sim=pybullet"], "sim.engine=pybullet cannot hold T1: play it on sim=league_mujoco or league"),
    (["robot=nao0", "sim=league"], "sim.engine=league cannot hold NAO type 0"),
    (["robot=t1", "mode=evaluate", f"behaviour.file={ROOT / 'experiments/getup/best_getup_a.xml'}"],
     "was made for robot.type_id=0 (this run has robot.model=T1): add robot=nao0"),
    (["robot=t1", "task.start=fall_zero"], "T1 cannot start from fall_back_zero"),
    (["robot=t1", "task.after_pose=squat"], "a league robot has zero and bent_knees"),
    (["+behaviour.gains.kp_legs=[100,150]"], "behaviour.gains.kp_legs: no such gain: this engine takes none"),
    (["robot=t1", "+behaviour.gains.kp_arms=[10,20]"], "no such gain: this engine's are kp_legs, kd_legs"),
    (["robot=t1", "+behaviour.gains.kp_legs=[150,100]"], "behaviour.gains.kp_legs=[150.0, 100.0]: give [lower, upper]"),
])
def test_what_a_league_robot_cannot_play_is_one_line(tmp_path, args, words):
    out = cli_run([f"hydra.run.dir={tmp_path}", *args, "optimiser.max_generations=1"])
    assert out.returncode == 2, out.stderr[-2000:]
    text = out.stdout + out.stderr
    errors = [ln for ln in text.splitlines() if "[ERROR]" in ln]
    assert len(errors) == 1 and words in errors[0], text
    assert "Traceback" not in text


def test_a_server_that_dies_is_one_line_and_its_trial_runs_again_on_a_new_one(caplog):
    import os
    import signal

    spec = WorldSpec("T1", LeagueWorldSettings(world="server"), SPEC.referee, SPEC.server,
                     GetUpSettings(fall="back", timeout=0.6, stand_tolerance=0.05, after_pose="bent_knees"))
    ev = SerialEvaluator(spec)
    try:
        first = ev.evaluate([EvalJob(SIT_UP, 1)])[0]
        dead = ev.task.env.sim.link.pids[0]
        os.kill(dead, signal.SIGKILL)
        again = ev.evaluate([EvalJob(SIT_UP, 1)])[0]
        assert ev.task.env.sim.link.pids[0] != dead
    finally:
        ev.close()
    assert math.isfinite(again.fitness) and not again.sim_failed and again.cycles == first.cycles
    died = [r.getMessage() for r in caplog.records if "stopped answering" in r.getMessage()]
    assert len(died) == 1 and "a new world, the trial (seed 1) again" in died[0]


def test_a_run_on_the_server_killed_outright_leaves_no_server_behind(tmp_path):
    """kill -9 of a mode=evaluate sim=league run whose two workers each play on a server of their own."""
    import signal
    import subprocess
    import sys
    import time

    import psutil

    proc = subprocess.Popen([sys.executable, "-m", "nao_lab.cli", f"hydra.run.dir={tmp_path}", "mode=evaluate", "robot=t1",
                             "sim=league", f"behaviour.file={_sit_up_file(tmp_path)}", "evaluate.trials=40",
                             "evaluate.workers=2"], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.time() + 120
        servers = []
        while time.time() < deadline and len(servers) < 2:
            time.sleep(0.2)
            try:
                servers = [p for p in psutil.Process(proc.pid).children(recursive=True) if "rcssservermj" in " ".join(p.cmdline())]
            except psutil.Error:
                servers = []
        assert len(servers) == 2, "two servers, one a worker"
        everything = psutil.Process(proc.pid).children(recursive=True)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
        _, alive = psutil.wait_procs(everything, timeout=15)
        assert [p for p in alive if p.is_running() and p.status() != psutil.STATUS_ZOMBIE] == []
    finally:
        if proc.poll() is None:
            proc.kill()


def _sit_up_file(tmp_path):
    path = tmp_path / "sit_up.xml"
    xml_io.save(SlotBehaviour(SIT_UP.slots, recorded={"robot.model": "T1", "task.name": "getup"}), path, T1)
    return path


def test_a_replayed_t1_get_up_is_recorded_with_its_meshes_and_its_episode_is_the_trial(tmp_path):
    """mode=replay robot=t1: every MJCF mesh once, every body moved each cycle of the episode, the
    head's height and joints as series; the recorded episode's outcome is mode=evaluate's trial."""
    from tests.recorders.test_rerun import _rows

    path = _sit_up_file(tmp_path)
    out = cli_run([f"hydra.run.dir={tmp_path / 'replay'}", "mode=replay", "robot=t1", f"behaviour.file={path}",
                   "replay.noise=true", "task.timeout=1.0"])
    assert out.returncode == 0, out.stderr[-2000:]
    judged = cli_run([f"hydra.run.dir={tmp_path / 'judged'}", "mode=evaluate", "robot=t1", f"behaviour.file={path}",
                      "evaluate.trials=1", "evaluate.workers=1", "task.timeout=1.0"])
    assert judged.returncode == 0, judged.stderr[-2000:]
    replayed = json.loads((tmp_path / "replay" / "replay.json").read_text())
    assert replayed["outcomes"][0]["fitness"] == json.loads((tmp_path / "judged" / "evaluation.json").read_text())["fitness_mean"]
    rows, static = _rows(tmp_path / "replay" / "recording.rrd")
    root = f"/episodes/{replayed['episodes'][0]}"
    assert len({p for p in static if "/mesh" in p}) == len(T1.visuals) == 24
    cycles = replayed["outcomes"][0]["cycles"] + 1  # and the reset's
    for body in T1.bodies:
        assert rows[f"{root}/robot/{body}"] == cycles, body
    assert rows[f"{root}/series/head_height"] == cycles and rows[f"{root}/series/joints/rlj4/angle"] == cycles


def test_a_t1_policy_is_trained_with_ppo_and_judged_on_the_server(tmp_path):
    """optimiser=ppo robot=t1: TorchRL's PPO over the same get-up episode on the lean world; its
    policy played on rcssservermj; a NAO told to play it is one line."""
    from tests.optimisers.test_ppo import SMALL

    small = [a for a in SMALL if not a.startswith(("sim=", "optimiser.summary_trials", "evaluate."))]
    run = cli_run([f"hydra.run.dir={tmp_path / 'run'}", "robot=t1", *small, "optimiser.total_frames=128",
                   "optimiser.summary_trials=1", "evaluate.workers=1"])
    assert run.returncode == 0, run.stderr[-3000:]
    policy = tmp_path / "run" / "policy.pt"
    judged = cli_run([f"hydra.run.dir={tmp_path / 'judged'}", "mode=evaluate", "robot=t1", "sim=league", "behaviour=neural",
                      f"behaviour.checkpoint={policy}", "evaluate.trials=1", "evaluate.workers=1", "task.timeout=1.0"])
    assert judged.returncode == 0, judged.stderr[-3000:]
    assert json.loads((tmp_path / "judged" / "evaluation.json").read_text())["trials"] == 1
    nao = cli_run([f"hydra.run.dir={tmp_path / 'nao'}", "mode=evaluate", "robot=nao0", "behaviour=neural",
                   f"behaviour.checkpoint={policy}"])
    assert nao.returncode == 2 and "was made for robot.model=T1: add robot=t1" in nao.stdout + nao.stderr


def test_the_lean_world_reports_the_robots_own_limbs_colliding_and_the_server_not_measured():
    """rcsssmj 0.2.1's referee judges no self-collision: nao-lab reports the deepest contact between
    the robot's own geoms (MuJoCo's), none standing, some with the legs crossed; NaN on the server."""
    from nao_lab.sim.league_sim import LeagueSimulator
    from nao_lab.tasks.getup import describe, summarise

    sim = LeagueSimulator(T1, LeagueWorldSettings(), ServerSettings())
    try:
        sim.reset("standing_bent_knees")
        q = T1.pose_deg("bent_knees")
        for _ in range(25):
            sim.step_targets(np.radians(q))
        assert sim.deepest_penetration == 0.0 and sim.last.touching()  # feet on the ground: the lean world's contacts
        q[T1.joint_names.index("llj2")], q[T1.joint_names.index("rlj2")] = -40.0, 40.0  # the hips rolled in: legs cross
        for _ in range(50):
            sim.step_targets(np.radians(q))
        assert 0.001 < sim.deepest_penetration < 0.05
    finally:
        sim.close()
    server = SerialEvaluator(WorldSpec("T1", LeagueWorldSettings(world="server"), SPEC.referee, SPEC.server,
                                       replace_task(SPEC.task, timeout=0.4)))
    try:
        outs = server.evaluate([EvalJob(SIT_UP, 1)])
    finally:
        server.close()
    assert math.isnan(outs[0].deepest)
    assert "self-penetration not measured" in describe(summarise(outs))


def replace_task(task, **changes):
    from dataclasses import replace

    return replace(task, **changes)
