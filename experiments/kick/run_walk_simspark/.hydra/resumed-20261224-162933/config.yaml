robot:
  type_id: 0
sim:
  engine: pybullet
  cycle: 0.02
  time_step: 0.005
  solver_iterations: 50
  lateral_friction: 5.0
  spinning_friction: 0.0
  rolling_friction: 0.0
  contact_stiffness: 0.0
  contact_damping: 0.0
  contact_erp: 0.2
  drag: bodies
  grip: 0.0
  grip_cap: 1.0
  hold_gain: 0.1
  hold_window: 0.035
  ball_rolling_friction: 0.0
  ball_robot_bounce: 0.0
server:
  action_delay: 1
  beam_noise_xy: ${evaluate.beam_noise_xy}
  beam_noise_angle: ${evaluate.beam_noise_angle}
  noise_joint: ${evaluate.noise_joint}
  noise_gyro: 0.0
  noise_acc: 0.0
  noise_frp: 0.0
  noise_command: ${evaluate.noise_command}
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
  name: getup
  fall: back
  start: fall
  timeout: 10.0
  standing_height: null
  stand_tolerance: 0.02
  stand_ceiling: null
  stand_hold: 0.5
  after_pose: zero
  after_move: harmonised
  still_time: 1.0
  foul_penalty: 0.5
  airborne_penalty: 2.0
  time_floor: 1.5
  near_foul_depth: 0.0
  near_foul_penalty: 0.0
  sway_penalty: 0.0
  observe_time: false
  extra_starts: []
  extra_share: 0.5
reward:
  name: getup_discounted
  gamma: 0.98
  upright_weight: 0.0
  joint_speed_weight: 0.0
  stand_to_timeout: false
behaviour:
  slots: 5
  symmetric: true
  profile: sinusoidal
  init_file: experiments/getup/best_getup_a.xml
  search_radius: 10.0
  delta_min: 0.06
  delta_max: 0.5
  search_all_joints: false
  gains: {}
  switch: {}
  file: null
  name: slots
optimiser:
  name: cma
  popsize: 16
  sigma0: 0.04
  seed: 1
  max_generations: 30
  max_wall_time: 7800.0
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
resume: experiments/kick/run_walk_simspark
modules: []
