"""Typed config schemas, stored in Hydra's ConfigStore.

``conf/config.yaml`` extends ``nao_lab_schema``, so a misspelt key or a wrong type fails
at compose time with the key named. Every value lives in ``conf/`` with a comment (no
defaults hidden here: fields are MISSING until a YAML file sets them). Each group's node
carries a ``_target_`` that ``instantiate`` turns into a plain settings object; code past
``build_*`` never sees a DictConfig.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional
from hydra.core.config_store import ConfigStore
from omegaconf import MISSING


@dataclass
class RobotConf:
    _target_: str = "nao_lab.robot.build_robot"
    type_id: int = MISSING


@dataclass
class SimConf:
    _target_: str = "nao_lab.sim.pybullet_backend.PybulletSettings"
    cycle: float = MISSING
    time_step: float = MISSING
    solver_iterations: int = MISSING
    lateral_friction: float = MISSING
    spinning_friction: float = MISSING
    rolling_friction: float = MISSING
    contact_stiffness: float = MISSING
    contact_damping: float = MISSING
    contact_erp: float = MISSING
    drag: str = MISSING
    grip: float = MISSING
    grip_cap: float = MISSING
    ball_rolling_friction: float = MISSING
    ball_robot_bounce: float = MISSING
    hold_gain: float = MISSING
    hold_window: float = MISSING


@dataclass
class ServerConf:
    _target_: str = "nao_lab.sim.simulator.ServerSettings"
    action_delay: int = MISSING
    beam_noise_xy: float = MISSING
    beam_noise_angle: float = MISSING
    noise_joint: float = MISSING
    noise_gyro: float = MISSING
    noise_acc: float = MISSING
    noise_frp: float = MISSING
    noise_command: float = MISSING
    blowup_speed: float = MISSING


@dataclass
class RefereeConf:
    _target_: str = "nao_lab.sim.referee.RefereeSettings"
    mode: str = MISSING
    tolerance: float = MISSING
    penalty: str = MISSING
    frozen_time: float = MISSING
    thaw_time: float = MISSING
    allowance_poses: list[str] = MISSING


@dataclass
class GetUpTaskConf:
    name: str = MISSING
    fall: str = MISSING
    start: str = MISSING
    timeout: float = MISSING
    standing_height: float = MISSING
    lying_height: float = MISSING
    stand_tolerance: float = MISSING
    stand_hold: float = MISSING
    after_pose: str = MISSING
    after_move: str = MISSING
    still_time: float = MISSING
    foul_penalty: float = MISSING
    airborne_penalty: float = MISSING
    time_floor: float = MISSING
    near_foul_depth: float = MISSING
    near_foul_penalty: float = MISSING
    sway_penalty: float = MISSING


@dataclass
class KickTaskConf:
    name: str = MISSING
    robot_position: list[float] = MISSING
    field_size: list[float] = MISSING
    kicking_foot: str = MISSING
    ball_offset: list[float] = MISSING
    ball_noise: float = MISSING
    stance: str = MISSING
    after_move: str = MISSING
    settle_time: float = MISSING
    timeout: float = MISSING
    stop_speed: float = MISSING
    fall_height: float = MISSING
    fall_watch: float = MISSING
    rollout_distance: float = MISSING
    target_box: list[float] = MISSING
    target: Optional[list[float]] = MISSING
    foul_penalty: float = MISSING
    fall_penalty: float = MISSING
    near_foul_depth: float = MISSING
    near_foul_penalty: float = MISSING
    sway_penalty: float = MISSING


@dataclass
class RewardConf:
    name: str = MISSING


@dataclass
class GetUpRewardConf:
    name: str = MISSING
    gamma: float = MISSING


@dataclass
class BehaviourConf:
    slots: int = MISSING
    symmetric: bool = MISSING
    profile: str = MISSING
    init_file: Optional[str] = MISSING
    search_radius: float = MISSING
    delta_min: float = MISSING
    delta_max: float = MISSING
    search_all_joints: bool = MISSING
    file: Optional[str] = MISSING


@dataclass
class OptimiserConf:
    name: str = MISSING
    popsize: int = MISSING
    sigma0: float = MISSING
    seed: int = MISSING
    max_generations: int = MISSING
    max_wall_time: float = MISSING
    target_fitness: Optional[float] = MISSING
    trials: int = MISSING
    workers: int = MISSING
    checkpoint_every: int = MISSING
    summary_trials: int = MISSING
    options: dict[str, Any] = field(default_factory=dict)


@dataclass
class EvaluateConf:
    trials: int = MISSING
    seed: int = MISSING
    workers: int = MISSING
    beam_noise_xy: float = MISSING
    beam_noise_angle: float = MISSING
    noise_joint: float = MISSING
    noise_command: float = MISSING
    target_grid: list[int] = MISSING


@dataclass
class EnvConf:
    start_pose: str = MISSING
    action_mode: str = MISSING
    ball: bool = MISSING


@dataclass
class DemoConf:
    seconds: float = MISSING
    amplitude_deg: float = MISSING
    frequency_hz: float = MISSING


@dataclass
class CheckConf:
    cycles: int = MISSING


@dataclass
class Config:
    robot: RobotConf = MISSING
    sim: SimConf = MISSING
    server: ServerConf = MISSING
    referee: RefereeConf = MISSING
    task: Any = MISSING  # GetUpTaskConf | KickTaskConf, chosen by the task's file
    reward: Any = MISSING  # RewardConf | GetUpRewardConf
    behaviour: BehaviourConf = MISSING
    optimiser: OptimiserConf = MISSING
    evaluate: EvaluateConf = field(default_factory=EvaluateConf)
    resume: Optional[str] = MISSING
    env: EnvConf = field(default_factory=EnvConf)
    demo: DemoConf = field(default_factory=DemoConf)
    check: CheckConf = field(default_factory=CheckConf)
    mode: str = MISSING
    seed: int = MISSING


def register() -> None:
    cs = ConfigStore.instance()
    cs.store(name="nao_lab_schema", node=Config)
    # Group schemas live in their own group, so `--help` and error messages list only real choices.
    cs.store(group="schema", name="robot", node=RobotConf)
    cs.store(group="schema", name="sim", node=SimConf)
    cs.store(group="schema", name="server", node=ServerConf)
    cs.store(group="schema", name="referee", node=RefereeConf)
    cs.store(group="schema", name="task", node=GetUpTaskConf)
    cs.store(group="schema", name="task_kick", node=KickTaskConf)
    cs.store(group="schema", name="reward", node=GetUpRewardConf)
    cs.store(group="schema", name="reward_kick", node=RewardConf)
    cs.store(group="schema", name="behaviour", node=BehaviourConf)
    cs.store(group="schema", name="optimiser", node=OptimiserConf)
