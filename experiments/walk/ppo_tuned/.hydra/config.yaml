robot:
  type_id: 0
sim:
  engine: mujoco
  cycle: 0.02
  time_step: 0.02
  solver_iterations: 50
  friction: 7.0
  drag: bodies
  contacts: ode
  ball_robot_erp: 0.0678
  ball_robot_cfm: 0.00459
  ball_robot_slip: 0.0282
  ball_robot_bounce: 0.846
  ground_robot_erp: 0.4
  ground_robot_cfm: 0.0001
  ground_robot_slip: 0.005
server:
  action_delay: 1
  beam_noise_xy: 0.0
  beam_noise_angle: 0.0
  noise_joint: 0.0
  noise_gyro: 0.0
  noise_acc: 0.0
  noise_frp: 0.0
  noise_command: 0.0
  blowup_speed: 50.0
  noise_mass: 0.0
  noise_torque: 0.0
  noise_friction: 0.0
  noise_softness: 0.0
  noise_delay: 0.0
referee:
  mode: penetration
  tolerance: 0.004
  penalty: freeze
  frozen_time: 1.0
  thaw_time: 2.0
  allowance_poses:
  - zero
  - fcp_zero
task:
  name: walk
  distance: 5.0
  direction: 0.0
  direction_noise: 0.0
  heading: null
  heading_tolerance: 20.0
  arrive_radius: 0.2
  timeout: 20.0
  start_pose: standing_bent_knees
  fall_height: 0.25
  fall_penalty: 0.5
  foul_penalty: 0.5
  clock_period: 0.5
reward:
  name: walk_progress
  deviation_weight: 0.0
  effort_weight: 0.0
  alive_bonus: 0.02
behaviour:
  slots: 5
  symmetric: true
  profile: sinusoidal
  init_file: null
  search_radius: 45.0
  delta_min: 0.06
  delta_max: 1.0
  search_all_joints: false
  gains: {}
  switch: {}
  file: null
  name: slots
optimiser:
  name: ppo
  frames_per_batch: 2048
  total_frames: 5000000
  max_wall_time: 1800.0
  epochs: 10
  minibatch: 64
  lr: 0.0003
  clip: 0.1
  entropy: 0.0
  gamma: 0.99
  lmbda: 0.95
  critic_coeff: 0.5
  max_grad_norm: 0.5
  normalize_advantage: true
  hidden:
  - 64
  - 64
  activation: tanh
  distribution: tanh_normal
  init_log_std: -1.0
  obs_clip: 10.0
  action_mode: delta
  delta_max: 3.0
  observe_action: true
  noisy_training: false
  workers: 1
  envs_per_worker: 16
  seed: 0
  eval_every: 25
  eval_episodes: 10
  checkpoint_every: 25
  logger: csv
  summary_trials: 200
  init_policy: null
  teachers: []
  teacher_episodes: 32
  teacher_noise: 0.0
  imitation_epochs: 100
  imitation_minibatch: 256
  imitation_lr: 0.001
  imitation_rounds: 0
recorder:
  name: none
evaluate:
  trials: 200
  seed: 7
  workers: 0
  beam_noise_xy: 0.01
  beam_noise_angle: 2.0
  noise_joint: 0.2
  noise_command: 0.05
  noise_mass: 0.0
  noise_torque: 0.0
  noise_friction: 0.0
  noise_softness: 0.0
  noise_delay: 0.0
  target_grid:
  - 4
  - 3
env:
  start_pose: standing_bent_knees
  ball: false
demo:
  seconds: 3.0
  amplitude_deg: 40.0
  frequency_hz: 0.5
check:
  cycles: 100
replay:
  episodes: 1
  noise: false
summarise:
  dir: null
  seed_keys:
  - optimiser.seed
  - evaluate.seed
mode: run
seed: 0
resume: null
modules: []
