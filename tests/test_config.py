"""The typed config: one definition per setting, the YAML's defaults are the classes', every
option and experiment builds its settings (and its search space), choices fail at compose time."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest
from hydra.errors import ConfigCompositionException
from omegaconf import OmegaConf

from nao_lab.paths import CONF_DIR
from nao_lab.errors import NaoLabError
from nao_lab.config import Config, preset, settings, typed
from tests.conftest import ROOT

GROUPS = ("robot", "sim", "server", "referee", "task", "reward", "behaviour", "optimiser", "recorder")
OPTIONS = [(g, p.stem) for g in GROUPS for p in sorted((CONF_DIR / g).glob("*.yaml"))]
EXPERIMENTS = sorted(p.stem for p in (CONF_DIR / "experiment").glob("*.yaml"))


@pytest.mark.parametrize("group, option", OPTIONS, ids=[f"{g}={o}" for g, o in OPTIONS])
def test_every_option_builds_its_settings(compose, group, option):
    overrides = [f"{group}={option}"]
    if group == "reward" and option.startswith(("kick", "target")):
        overrides.append("task=targeted_kick")  # a kick reward needs a kick (target_distance a target)
    if group == "reward" and option == "targeted_kick":
        overrides = ["task=targeted_kick"]
    assert isinstance(settings(compose(*overrides)[group]), type(preset(group, option)))  # composed: its class
    # every value the option's file sets reaches its object (a key dropped or mistyped on the way would not);
    # the file alone, as the composition may lay other files over it (conf/task_optimiser)
    obj = preset(group, option)
    own = OmegaConf.to_container(OmegaConf.load(CONF_DIR / group / f"{option}.yaml"), resolve=False)
    own.pop("defaults", None)
    for key, value in own.items():
        if isinstance(value, str) and "${" in value:
            continue  # an interpolation: resolved by the composition, checked by the options that use it
        got = getattr(obj, key)
        got = list(got) if isinstance(got, tuple) else getattr(got, "value", got)
        if isinstance(value, list) and value and isinstance(value[0], list):
            got = [list(v) for v in got]
        assert got == value, f"{group}={option}: {key} is {got!r}, its file says {value!r}"


# (group, option) -> the class whose defaults that option's YAML must equal
DEFAULTS = [("robot", "nao0"), ("sim", "pybullet"), ("sim", "mujoco"), ("server", "league"), ("referee", "penetration"),
            ("task", "getup"), ("task", "kick"), ("reward", "getup_discounted"), ("behaviour", "slots"),
            ("optimiser", "cma"), ("optimiser", "ppo"), ("behaviour", "neural"), ("recorder", "rerun"),
            ("recorder", "none")]


@pytest.mark.parametrize("group, option", DEFAULTS, ids=[f"{g}={o}" for g, o in DEFAULTS])
def test_a_class_defaults_are_its_default_files(compose, group, option):
    """One home per setting: the class reads its defaults from its default option's file, so what
    code builds without the config is that file (composed, and read without Hydra)."""
    extra = ["reward=kick_slot_gated"] if option == "kick" else []
    obj = settings(compose(f"{group}={option}", "~task_optimiser", *extra)[group])  # the file alone, no pair tweaks
    assert type(obj).DEFAULTS_FILE == f"conf/{group}/{option}.yaml"
    assert obj == type(obj)() == preset(group, option)


def test_a_default_is_read_from_its_file_and_a_missing_one_is_refused(tmp_path, monkeypatch):
    """``defaults_from``: a changed file changes the class's default; a ``CONF`` field the file does
    not set, or sets to an interpolation, fails when the class is made, naming the field."""
    from dataclasses import dataclass

    import nao_lab.settings as S

    (tmp_path / "toy").mkdir()
    (tmp_path / "toy" / "a.yaml").write_text("defaults: [x]\nspeed: 2.5  # m/s\nnames: [a, b]\nlink: ${other}\n")
    monkeypatch.setattr(S, "CONF_DIR", tmp_path)

    @dataclass(frozen=True)
    @S.defaults_from("toy/a")
    class Toy:
        speed: float = S.within(S.CONF, 0.0, 10.0)
        names: tuple[str, ...] = S.CONF
        kept: int = 3  # not in the file: the class's own

    assert Toy() == Toy(2.5, ("a", "b"), 3) and Toy.DEFAULTS_FILE == "conf/toy/a.yaml"
    with pytest.raises(TypeError, match="Bad.gone: conf/toy/a.yaml sets no gone"):
        @S.defaults_from("toy/a")
        class Bad:
            gone: float = S.CONF
    with pytest.raises(TypeError, match="link is an interpolation"):
        @S.defaults_from("toy/a")
        class Linked:
            link: str = S.CONF


def test_the_kick_reward_default_and_the_root_keys_match_their_classes(compose):
    cfg = compose("task=kick")
    assert settings(cfg.reward) == type(settings(cfg.reward))()  # kick_slot_gated, eq. 6.3
    root = OmegaConf.to_container(OmegaConf.structured(Config))
    mine = OmegaConf.to_container(compose())
    for key in ("evaluate", "env", "demo", "check", "replay", "summarise", "mode", "seed", "resume"):
        assert mine[key] == root[key], key


def test_the_targeted_kick_is_the_kick_plus_its_target(compose):
    kick, targeted = settings(compose("task=kick").task), settings(compose("task=targeted_kick").task)
    assert targeted == replace(kick, name="targeted_kick") and targeted.targeted and not kick.targeted
    text = (CONF_DIR / "task" / "targeted_kick.yaml").read_text()
    assert "- kick" in text and "stance:" not in text  # only its differences


@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_every_experiment_builds_its_world_task_and_search_space(compose, experiment):
    from nao_lab.behaviours import xml_io
    from nao_lab.paths import project_path
    from nao_lab.skills import make_encoding
    from nao_lab.worlds import build_parts, world_spec

    cfg = typed(compose(f"experiment={experiment}"))
    try:
        parts = build_parts(cfg)
    except NaoLabError as err:
        if "is not built" not in str(err):
            raise
        pytest.skip(f"{experiment} plays on a server not built here: {err}")
    spec, eval_spec = world_spec(cfg, parts), world_spec(cfg, parts, evaluation=True)
    assert eval_spec.server.beam_noise_xy == cfg.evaluate.beam_noise_xy
    b, o = settings(cfg.behaviour), settings(cfg.optimiser)
    if o.name == "ppo":  # a policy's search space is its environment's
        from nao_lab.tasks import policy_env

        env = policy_env(world_spec(cfg, parts, neural=True, observe_action=o.observe_action))
        assert env.observation_space.shape[0] > 0 and env.action_space.shape[0] == 20
        env.close()
        return
    init = None
    if b.init_file:
        path = project_path(b.init_file)
        if not path.exists():
            pytest.skip(f"{path} is absent: {experiment} starts from a file in ../shared beside the checkout")
        init = xml_io.load_gait(path) if b.name == "gait" else xml_io.load(path, parts.robot)
    encoding = make_encoding(b, parts.robot, spec.task, init, parts.sim)
    behaviour = encoding.decode(encoding.initial())
    assert o.popsize >= 2
    if b.name == "gait":  # every parameter searched unless behaviour.searched names some
        assert encoding.dimension == (len(b.searched) or len(behaviour.params))
        return
    assert encoding.dimension >= b.slots
    assert behaviour.profile == b.profile and len(behaviour.slots) >= b.slots


def test_the_engines_and_fc_portugals_procedure_compose_into_their_settings(compose):
    from nao_lab.sim.backend import Drag
    from nao_lab.sim.mujoco_backend import Contacts

    cfg = typed(compose("sim=mujoco", "sim.contacts=soft", "task.start=fall_zero", "task.after_move=fcp"))
    sim, task = settings(cfg.sim), settings(cfg.task)
    assert sim.contacts == Contacts.soft and sim.drag == Drag.bodies and sim.substeps == 1
    assert task.start_pose == "fall_back_zero" and task.after_move == "fcp"


@pytest.mark.parametrize("override, key", [
    ("sim.drag=sometimes", "drag"), ("task.fall=sideways", "fall"), ("referee.penalty=harsh", "penalty"),
    ("behaviour.profile=cubic", "profile"), ("mode=dance", "mode"), ("env.start_pose=flying", "start_pose"),
    ("task.after_pose=lotus", "after_pose"), ("reward.name=sparkle", "name"),
    ("sim=mujoco sim.contacts=glue", "contacts"), ("task.start=jumping", "start"),
])
def test_a_bad_choice_fails_when_the_config_is_composed(compose, override, key):
    with pytest.raises(ConfigCompositionException) as err:
        compose(*override.split())
    assert key in str(err.value.__cause__ or err.value)


def test_import_nao_lab_registers_the_environments_with_the_tasks_time_limits():
    ids = ["NaoLab/Nao-v0", "NaoLab/GetUp-v0", "NaoLab/Kick-v0", "NaoLab/TargetedKick-v0", "NaoLab/T1-v0", "NaoLab/K1-v0"]
    code = f"import gymnasium as gym, nao_lab; print(*(i in gym.registry for i in {ids!r}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["True"] * len(ids)
    import gymnasium as gym

    from nao_lab.robot.facts import CYCLE
    from nao_lab.tasks.kick import KickSettings

    # the cycle is one fact: every engine's preset takes it
    assert CYCLE == 0.02 and {preset("sim", p).cycle for p in ("pybullet", "pybullet_fast", "mujoco")} == {CYCLE}
    # a task's id truncates at its task's timeout, the one in its settings: 10 s, 15 s, or what the task says
    made = [gym.make(i, sim="pybullet_fast", **kw) for i, kw in (("NaoLab/Nao-v0", {}), ("NaoLab/GetUp-v0", {}),
                                                                 ("NaoLab/Kick-v0", {}), ("NaoLab/TargetedKick-v0", {}),
                                                                 ("NaoLab/Kick-v0", {"task": KickSettings(timeout=2.0)}))]
    try:
        assert [e.unwrapped.max_cycles for e in made] == [500, 500, 750, 750, 100]
        assert [e.unwrapped.task.settings.name for e in made[2:]] == ["kick", "targeted_kick", "kick"]
    finally:
        for e in made:
            e.close()


def test_gymnasium_make_gives_the_faithful_preset_unless_told():
    import gymnasium as gym

    from nao_lab.rewards.getup import GetUpRewardSettings
    from nao_lab.tasks.getup import GetUpSettings

    import nao_lab  # noqa: F401

    env = gym.make("NaoLab/Nao-v0")
    fast = gym.make("NaoLab/Nao-v0", sim="pybullet_fast", referee="simspark")
    kick = gym.make("NaoLab/TargetedKick-v0", sim=preset("sim", "pybullet_fast"))
    getup = gym.make("NaoLab/GetUp-v0", sim="mujoco", task=GetUpSettings(fall="either"),
                     reward=GetUpRewardSettings(name="getup_progress"))
    getup.reset(seed=0)
    _, r, *_ , info = getup.step(getup.action_space.sample())
    assert r == info["reward_getup_progress"] and getup.unwrapped.max_cycles == 500
    getup.close()
    try:
        assert env.unwrapped.sim.backend.settings == preset("sim", "pybullet")
        assert env.unwrapped.sim.backend.settings.hold_gain == 0.1  # not the creeping motors
        assert fast.unwrapped.sim.backend.settings == preset("sim", "pybullet_fast")
        assert fast.unwrapped.sim.referee.settings.mode == "simspark"
        assert kick.unwrapped.task.settings.targeted
        obs, _ = kick.reset(seed=0, options={"target": (5.0, 1.0)})
        assert kick.observation_space.contains(obs)
    finally:
        env.close(), fast.close(), kick.close()
    with pytest.raises(ValueError, match="is not a preset: choose one of ensemble, league, league_mujoco, mujoco, pybullet, pybullet_fast, simspark"):
        preset("sim", "bullet")


def test_tasks_use_only_the_simulators_and_environments_public_interface():
    """Nothing reaches into another layer's private fields (the seam a second engine uses)."""
    for path in (ROOT / "nao_lab" / "tasks").glob("*.py"):
        text = path.read_text()
        for needle in (".backend.", ".raw.", "._fouls", "p.raw", "sim.referee"):
            assert needle not in text, f"{path.relative_to(ROOT)} uses {needle}"


def test_nao_env_builds_its_simulator_from_the_engine_registry():
    from nao_lab.envs import nao_env

    text = Path(nao_env.__file__).read_text()
    assert "PybulletBackend" not in text and "make_simulator" in text


@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_the_default_runs_pair_tweaks_change_no_experiment(compose, experiment):
    """conf/task_optimiser/getup_cma_slots.yaml shapes the default run only: an experiment says what it
    needs itself, so the pair's file cannot move its results."""
    with_pair = OmegaConf.to_container(compose(f"experiment={experiment}"))
    without = OmegaConf.to_container(compose(f"experiment={experiment}", "~task_optimiser"))
    assert with_pair == without


@pytest.mark.parametrize("robot_type", range(5))
def test_fc_portugals_kick_experiments_put_the_ball_where_the_server_trace_did(compose, robot_type):
    """experiment=fcp_kick_r<N>'s ball offset is the trace's offset from the head carried to the
    right foot through this type's Zero_Bent_Knees (what evaluate_fcp.py computed before)."""
    import json

    import numpy as np

    from nao_lab.robot import build_robot
    from nao_lab.robot.kinematics import body_poses
    from nao_lab.sim.poses import named_joint_angles
    from tests.conftest import shared_file

    trace = json.loads(shared_file("reference", "simspark_traces", f"r{robot_type}_kick.json").read_text())
    robot = build_robot(robot_type)
    poses = body_poses(robot, named_joint_angles(robot, "bent_knees"))
    d = poses["head"][0] - poses["rfoot"][0]
    head = trace["notes"]["ball_offset_from_head_xy"]
    cfg = compose(f"experiment=fcp_kick_r{robot_type}")
    assert cfg.robot.type_id == robot_type and cfg.task.name == "kick"
    assert list(cfg.task.ball_offset) == pytest.approx([head[0] + d[0], head[1] + d[1]], abs=6e-5)
    assert typed(cfg).behaviour.file.endswith(f"/r{robot_type}/Kick_Motion.xml")


def test_fc_portugals_getup_experiment_names_its_file_from_the_type_and_fall(compose):
    cfg = typed(compose("experiment=fcp_getup", "robot=nao3", "task.fall=front"))
    assert cfg.behaviour.file == "../shared/fcp/behaviors/slot/r3/Get_Up_Front.xml"


@pytest.mark.parametrize("override, words", [
    ("recorder=rerun recorder.every=0", r"recorder.every=0 must be in \[1, 10000000\]"),
    ("replay.episodes=0", r"replay.episodes=0 must be in \[1, 10000\]"),
    # issue 25: every number finite, sizes, counts, seeds and times capped, the range in the message
    ("optimiser.sigma0=inf", "optimiser.sigma0=inf must be a finite number"),
    ("optimiser.sigma0=1e308", r"optimiser.sigma0=1e\+308 must be in \(0.0, 1.0\]"),
    ("optimiser.seed=-1", r"optimiser.seed=-1 must be in \[0, 4294967295\]"),
    ("optimiser.seed=99999999999999999999", r"optimiser.seed=99999999999999999999 must be in \[0, 4294967295\]"),
    ("task.timeout=inf", "task.timeout=inf must be a finite number"),
    ("task.timeout=1e308", r"task.timeout=1e\+308 must be in \(0.0, 600.0\]"),
    ("task=kick task.timeout=nan", "task.timeout=nan must be a finite number"),
    ("optimiser.popsize=100000000", r"optimiser.popsize=100000000 must be in \[2, 10000\]"),
    ("behaviour.slots=1000", r"behaviour.slots=1000 must be in \[1, 64\]"),
    ("optimiser.max_wall_time=nan", "optimiser.max_wall_time=nan must be a finite number"),
    ("optimiser.target_fitness=nan", "optimiser.target_fitness=nan must be a finite number"),
    ("sim.lateral_friction=inf", "sim.lateral_friction=inf must be a finite number"),
    ("sim=mujoco sim.friction=-inf", "sim.friction=-inf must be a finite number"),
    ("server.noise_joint=nan", "server.noise_joint=nan must be a finite number"),
    ("optimiser=ppo optimiser.hidden=[64,100000]", r"optimiser.hidden=\(64, 100000\) must be in \[1, 4096\]"),
    ("optimiser=ppo optimiser.total_frames=1000000000000", r"must be in \[1, 100000000000\]"),
    ("optimiser=ppo optimiser.minibatch=4096", "optimiser.minibatch=4096 exceeds"),
    ("optimiser=ppo optimiser.envs_per_worker=3", "must be a multiple of optimiser.workers x optimiser.envs_per_worker"),
    ("optimiser=ppo optimiser.gamma=1.5", r"optimiser.gamma=1.5 must be in \(0.0, 1.0\]"),
    ("optimiser=ppo optimiser.hidden=[]", "optimiser.hidden=\\[\\] must list"),
    ("reward=getup_height reward.upright_weight=-1", "must be >= 0"),
])
def test_the_new_settings_refuse_bad_values(compose, override, words):
    from nao_lab.errors import NaoLabError

    cfg = typed(compose(*override.split()))
    group = override.split()[-1].split(".")[0]
    with pytest.raises(NaoLabError, match=words):
        settings(cfg[group])


def test_the_evaluator_and_recorder_choices_compose(compose):
    cfg = typed(compose("optimiser.evaluator=ray", "optimiser.ray_address=10.0.0.5:6379", "recorder=rerun",
                        "recorder.mode=connect"))
    o, r = settings(cfg.optimiser), settings(cfg.recorder)
    assert o.evaluator == "ray" and o.ray_address == "10.0.0.5:6379" and r.mode == "connect"
    with pytest.raises(ConfigCompositionException):
        compose("optimiser.evaluator=dask")


def test_ppo_composes_with_table_5_2_and_every_task(compose):
    """optimiser=ppo's defaults are the dissertation's Table 5.2; it needs none of the slot settings."""
    o = settings(typed(compose("optimiser=ppo")).optimiser)
    assert (o.frames_per_batch, o.clip, o.entropy, o.epochs, o.lr, o.minibatch, o.gamma, o.lmbda) == \
        (2048, 0.1, 0.0, 10, 1e-4, 64, 0.99, 0.95)
    for task, reward in (("getup", "getup_height"), ("getup", "getup_progress"), ("getup", "getup_progress_delta"),
                         ("getup", "getup_discounted"), ("kick", "kick_sparse"), ("targeted_kick", "target_distance")):
        cfg = typed(compose("optimiser=ppo", f"task={task}", f"reward={reward}", "behaviour=neural"))
        assert settings(cfg.reward).name == reward and settings(cfg.behaviour).checkpoint is None


def test_the_evaluation_noise_is_written_once_and_composed_where_a_search_uses_it(compose):
    """conf/noise/evaluation.yaml alone holds the evaluation's noise: no other conf file sets a
    noise key to a non-zero number or refers to evaluate's; an experiment that searches under it
    composes it into server, and changing the file's value would move both."""
    import re

    keys = ("beam_noise_xy", "beam_noise_angle", "noise_joint", "noise_command")
    for path in CONF_DIR.rglob("*.yaml"):
        if path == CONF_DIR / "noise" / "evaluation.yaml":
            continue
        # the default run's pair file refers to evaluate's (it may not choose a group: Hydra
        # forbids that in an interpolated option's subtree)
        refers = path == CONF_DIR / "task_optimiser" / "getup_cma_slots.yaml"
        for line in path.read_text().splitlines():
            m = re.match(r"\s*(\w+):\s*([^#]*)", line)
            if m and m.group(1) in keys:
                value = m.group(2).strip()
                ok = value == f"${{evaluate.{m.group(1)}}}" if refers else float(value) == 0.0
                assert ok, f"{path}: {line.strip()}"
    own = OmegaConf.load(CONF_DIR / "noise" / "evaluation.yaml")
    cfg = compose("experiment=getup_a_margin")
    for k in keys:
        assert cfg.server[k] == cfg.evaluate[k] == own[k] and own[k] > 0
    unbeamed = compose("experiment=getup_a")
    assert unbeamed.server.beam_noise_xy == 0.0 and unbeamed.server.noise_command == own.noise_command
