robot:
  type_id: 2
sim:
  engine: simspark
  root: null
  start_timeout: 60.0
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
referee:
  mode: simspark
  tolerance: 0.04
  penalty: freeze
  frozen_time: 1.0
  thaw_time: 2.0
  allowance_poses: []
task:
  name: getup
  fall: back
  start: fall_zero
  timeout: 10.0
  standing_height: 0.507
  stand_tolerance: 0.03
  stand_ceiling: null
  stand_hold: 0.5
  after_pose: bent_knees
  after_move: fcp
  still_time: 1.0
  foul_penalty: 0.5
  airborne_penalty: 2.0
  time_floor: 0.0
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
  profile: linear
  init_file: null
  search_radius: 45.0
  delta_min: 0.06
  delta_max: 1.0
  search_all_joints: false
  gains: {}
  file: ../shared/fcp/behaviors/slot/r${robot.type_id}/Get_Up_${nao_lab.title:${task.fall}}.xml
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
