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
  name: walk_speed
  deviation_weight: 0.0
  effort_weight: 0.0
  alive_bonus: 0.0
behaviour:
  name: gait
  init_file: null
  searched: []
  search_radius: 1.0
  file: experiments/walk/best_gait.xml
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
  trials: 200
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
