"""What mode=evaluate and mode=replay play: a behaviour file (its recorded settings applied) or a
policy file (``behaviour=neural``: in the world it was trained in, the command line's keys on top)."""

from __future__ import annotations

from dataclasses import replace

from omegaconf import DictConfig, OmegaConf

from nao_lab.behaviours import xml_io
from nao_lab.behaviours.gait import check_robot as check_gait_robot
from nao_lab.behaviours.neural import NeuralBehaviour
from nao_lab.config import settings, typed
from nao_lab.errors import NaoLabError
from nao_lab.paths import project_path
from nao_lab.tasks import check_plays, policy_env
from nao_lab.replay import apply_recorded, command_line, made_before, override_keys
from nao_lab.worlds import build_parts, world_spec


# what a policy's world is: taken from its file unless this command line sets it
WORLD_GROUPS = ("robot", "sim", "server", "referee", "task", "reward")


def played_policy(cfg: DictConfig):
    """(cfg as the policy's world, its parts, the policy, what it records) for ``behaviour.checkpoint``:
    the world groups come from the file's config, with the keys this command line sets on top
    (``task.fall=back``); a group this command line chooses (``sim=pybullet``) is its own."""
    b = settings(cfg.behaviour)
    if not b.checkpoint:
        raise NaoLabError("behaviour=neural needs behaviour.checkpoint=<policy.pt>")
    path = project_path(b.checkpoint)
    policy = NeuralBehaviour.load(path)
    made = OmegaConf.to_container(OmegaConf.create(policy.config), resolve=True)
    mine = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    mine["modules"] = list(dict.fromkeys([*(mine.get("modules") or []), *(made.get("modules") or [])]))  # its task's
    keys = override_keys(command_line())
    given = OmegaConf.create(mine)
    for group in WORLD_GROUPS:
        if group in made and group not in keys:  # a group chosen anew (task=kick) is the command line's
            theirs = OmegaConf.create(made_before(made[group]) if group == "sim" else made[group])
            for key in sorted(k for k in keys if k.startswith(group + ".")):  # a key set on top of the file's
                OmegaConf.update(theirs, key[len(group) + 1:], OmegaConf.select(given, key), merge=False)
            mine[group] = OmegaConf.to_container(theirs)
    theirs, chosen = made.get("robot") or {}, mine.get("robot") or {}
    if ("model" in theirs) != ("model" in chosen):  # a NAO's policy on a T1, or a T1's on a NAO
        made_for = f"robot.model={theirs['model']}" if "model" in theirs else f"robot.type_id={theirs.get('type_id')}"
        hint = f"robot={theirs['model'].lower()}" if "model" in theirs else f"robot=nao{theirs.get('type_id')}"
        raise NaoLabError(f"behaviour.checkpoint={path} was made for {made_for}: add {hint} to play it")
    played = typed(mine)
    recorded = {f"{g}.{k}": str(v) for g in ("robot", "task") for k, v in (made.get(g) or {}).items()}
    parts = build_parts(played)
    _check_fits(policy, world_spec(played, parts, neural=True, observe_action=policy.observe_action), path)
    return played, parts, policy, recorded


def _check_fits(policy: NeuralBehaviour, spec, path) -> None:
    """A policy plays only a world whose observations and actions it was made for (another task or
    robot type set on the command line may not be)."""
    env = policy_env(spec, policy.observe_action)
    try:
        n_obs, n_act = env.observation_space.shape[0], env.action_space.shape[0]
    finally:
        env.close()
    if (n_obs, n_act) != (policy.shape.observations, policy.shape.actions):
        raise NaoLabError(f"behaviour.checkpoint={path}: the policy takes {policy.shape.observations} observations and "
                          f"gives {policy.shape.actions} actions; this world ({spec.task.name}, robot type "
                          f"{spec.robot_type}) has {n_obs} and {n_act}")

def _recorded_file(cfg: DictConfig, mode: str, what: str, recorded_of):
    """(cfg with ``behaviour.file``'s recorded settings applied, its parts, the file's path, what it
    records): the config's mistakes first, then the file's (``recorded_of(path)``)."""
    b = settings(cfg.behaviour)
    if not b.file:
        raise NaoLabError(f"mode={mode} needs behaviour.file={what}")
    world_spec(cfg, build_parts(cfg), evaluation=True)
    path = project_path(b.file)
    recorded = recorded_of(path)
    cfg = apply_recorded(cfg, recorded, str(b.file), command_line())
    return cfg, build_parts(cfg), path, recorded


def played_slots(cfg: DictConfig, mode: str):
    """(cfg with ``behaviour.file``'s recorded settings applied, its parts, the behaviour, what it records)."""
    cfg, parts, path, recorded = _recorded_file(cfg, mode, "<xml> (either format)", xml_io.recorded)
    behaviour = replace(xml_io.load(path, parts.robot), profile=settings(cfg.behaviour).profile)
    return cfg, parts, behaviour, recorded


def played_gait(cfg: DictConfig, mode: str):
    """(cfg with ``behaviour.file``'s recorded settings applied, its parts, the gait, what it records)."""
    # the whole gait read first: a slot file given as a gait says so before its settings are applied
    cfg, parts, path, recorded = _recorded_file(cfg, mode, "<gait xml>", lambda p: xml_io.load_gait(p).recorded)
    try:
        check_gait_robot(parts.robot)
    except ValueError as err:
        raise NaoLabError(str(err)) from None
    return cfg, parts, xml_io.load_gait(path), recorded


def _gait_world(cfg: DictConfig, mode: str):
    cfg, parts, behaviour, recorded = played_gait(cfg, mode)
    return cfg, world_spec(cfg, parts, evaluation=True), behaviour, recorded


def _slots_world(cfg: DictConfig, mode: str):
    cfg, parts, behaviour, recorded = played_slots(cfg, mode)
    return cfg, world_spec(cfg, parts, evaluation=True), behaviour, recorded


def _policy_world(cfg: DictConfig, mode: str):
    cfg, parts, behaviour, recorded = played_policy(cfg)
    return cfg, world_spec(cfg, parts, evaluation=True, neural=True, observe_action=behaviour.observe_action), \
        behaviour, recorded


# behaviour.name -> what plays it: (cfg as played, the evaluation's world, the behaviour, what its file records)
PLAYERS = {"slots": _slots_world, "neural": _policy_world, "gait": _gait_world}


def played_world(cfg: DictConfig, mode: str, with_recorded: bool = False):
    """(cfg as played, the evaluation's world, the behaviour[, what its file records]) for
    ``behaviour.file`` (slots) or ``behaviour.checkpoint`` (``behaviour=neural``: its own world)."""
    check_plays(str(cfg.task.name), str(cfg.behaviour.name))
    cfg, spec, behaviour, recorded = PLAYERS[str(cfg.behaviour.name)](cfg, mode)
    return (cfg, spec, behaviour, recorded) if with_recorded else (cfg, spec, behaviour)
