robot:
  _target_: nao_lab.robot.build_robot
  type_id: 0
sim:
  _target_: nao_lab.sim.pybullet_backend.PybulletSettings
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
  ball_rolling_friction: 0.0
  ball_robot_bounce: 0.0
  hold_gain: 0.1
  hold_window: 0.035
server:
  _target_: nao_lab.sim.simulator.ServerSettings
  action_delay: 1
  beam_noise_xy: 0.01
  beam_noise_angle: 2.0
  noise_joint: 0.2
  noise_gyro: 0.0
  noise_acc: 0.0
  noise_frp: 0.0
  noise_command: 0.05
  blowup_speed: 50.0
referee:
  _target_: nao_lab.sim.referee.RefereeSettings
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
  standing_height: 0.54
  lying_height: 0.06
  stand_tolerance: 0.02
  stand_hold: 1.0
  after_pose: zero
  after_move: harmonised
  still_time: 0.5
  foul_penalty: 1.0
  airborne_penalty: 2.0
  time_floor: 1.5
  near_foul_depth: 0.0
  near_foul_penalty: 0.5
  sway_penalty: 1.0
reward:
  name: getup_discounted
  gamma: 0.98
behaviour:
  slots: 5
  symmetric: true
  profile: sinusoidal
  init_file: experiments/getup/run_getup_a_margin4/result.xml
  search_radius: 10.0
  delta_min: 0.06
  delta_max: 0.5
  search_all_joints: false
  file: null
optimiser:
  name: cma
  popsize: 16
  sigma0: 0.015
  seed: 2
  max_generations: 100000
  max_wall_time: 3300.0
  target_fitness: null
  trials: 20
  workers: 0
  checkpoint_every: 5
  summary_trials: 200
  options:
    tolfunhist: 0
evaluate:
  trials: 200
  seed: 7
  workers: 0
  beam_noise_xy: 0.01
  beam_noise_angle: 2.0
  noise_joint: 0.2
  noise_command: 0.05
  target_grid:
  - 4
  - 3
resume: null
env:
  start_pose: standing_bent_knees
  action_mode: targets
  ball: false
demo:
  seconds: 3.0
  amplitude_deg: 40.0
  frequency_hz: 0.5
check:
  cycles: 100
mode: run
seed: 0
