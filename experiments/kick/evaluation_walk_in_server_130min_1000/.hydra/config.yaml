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
  name: kick
  robot_position:
  - -12.0
  - 0.0
  field_size:
  - 30.0
  - 20.0
  kicking_foot: rfoot
  touch_by: feet
  ball_offset:
  - 0.168
  - -0.053
  ball_noise: 0.01
  stance: bent_knees
  after_move: direct
  settle_time: 0.5
  timeout: 15.0
  stop_speed: 0.01
  fall_height: 0.25
  fall_watch: 1.0
  rollout_distance: 1.0
  touch_time: 3.0
  target_box:
  - 0.0
  - 15.0
  - 0.0
  - 10.0
  target: null
  foul_penalty: 1.0
  fall_penalty: 0.5
  near_foul_depth: 0.0
  near_foul_penalty: 0.0
  sway_penalty: 0.0
  turn_penalty: 0.0
  approach: stand
  approach_gait: experiments/walk/best_gait.xml
  approach_distance:
  - 1.0
  - 2.0
  approach_timeout: 10.0
  switch_distance: 0.1
  switch_phase: 0.0
  switch_slow: 0.0
  switch_pace: 0.2
reward:
  name: kick_slot_gated
  approach_weight: 0.0
  progress_weight: 0.0
  linear_weight: 0.1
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
  file: experiments/kick/run_walk_simspark/result.xml
  name: slots
optimiser:
  name: cma
  popsize: 16
  sigma0: 0.25
  seed: 1
  max_generations: 30
  max_wall_time: 240.0
  target_fitness: null
  trials: 2
  workers: 0
  checkpoint_every: 5
  summary_trials: 200
  evaluator: process
  ray_address: null
  options: {}
recorder:
  name: none
evaluate:
  trials: 1000
  seed: 7
  workers: 1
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
mode: evaluate
seed: 0
resume: null
modules: []
