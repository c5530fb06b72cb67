hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: experiments/kick/grid_slots
    subdir: ${hydra.job.num}
  launcher:
    _target_: hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher
    n_jobs: -1
    backend: null
    prefer: processes
    require: null
    verbose: 0
    timeout: null
    pre_dispatch: 2*n_jobs
    batch_size: auto
    temp_folder: null
    max_nbytes: null
    mmap_mode: r
  sweeper:
    _target_: hydra._internal.core_plugins.basic_sweeper.BasicSweeper
    max_batch_size: null
    params: null
  help:
    app_name: nao-lab
    header: 'nao-lab: optimise low-level skills of the RoboCup 3D league''s simulated
      NAO (pybullet, Hydra)'
    footer: 'Examples: nao-lab mode=check robot=nao2 | nao-lab sim=pybullet_fast |
      nao-lab --cfg job'
    template: '${hydra.help.header}

      == Configuration groups ==

      Compose your configuration from those groups (group=option)


      $APP_CONFIG_GROUPS


      == Config ==

      Override anything in the config (foo.bar=value)


      $CONFIG


      ${hydra.help.footer}

      '
  hydra_help:
    template: 'Hydra (${hydra.runtime.version})

      See https://hydra.cc for more info.


      == Flags ==

      $FLAGS_HELP


      == Configuration groups ==

      Compose your configuration from those groups (For example, append hydra/job_logging=disabled
      to command line)


      $HYDRA_CONFIG_GROUPS


      Use ''--cfg hydra'' to Show the Hydra config.

      '
    hydra_help: ???
  hydra_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][HYDRA] %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
    root:
      level: INFO
      handlers:
      - console
    loggers:
      logging_example:
        level: DEBUG
    disable_existing_loggers: false
  job_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][%(name)s][%(levelname)s] - %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
      file:
        class: logging.FileHandler
        formatter: simple
        filename: ${hydra.runtime.output_dir}/${hydra.job.name}.log
    root:
      level: INFO
      handlers:
      - console
      - file
    disable_existing_loggers: false
  env: {}
  mode: MULTIRUN
  searchpath: []
  callbacks: {}
  output_subdir: .hydra
  overrides:
    hydra:
    - hydra.sweep.dir=experiments/kick/grid_slots
    - hydra.mode=MULTIRUN
    task:
    - experiment=kick_cma
    - behaviour.slots=2,3
    - optimiser.seed=0,1
    - optimiser.max_generations=8
    - optimiser.max_wall_time=0
    - optimiser.summary_trials=50
  job:
    name: nao-lab
    chdir: null
    override_dirname: behaviour.slots=2,3,experiment=kick_cma,optimiser.max_generations=8,optimiser.max_wall_time=0,optimiser.seed=0,1,optimiser.summary_trials=50
    id: ???
    num: ???
    config_name: config
    env_set: {}
    env_copy: []
    config:
      override_dirname:
        kv_sep: '='
        item_sep: ','
        exclude_keys: []
  runtime:
    version: 1.3.8
    version_base: '1.3'
    cwd: /work/main
    config_sources:
    - path: hydra.conf
      schema: pkg
      provider: hydra
    - path: /work/main/conf
      schema: file
      provider: main
    - path: ''
      schema: structured
      provider: schema
    output_dir: ???
    choices:
      experiment: kick_cma
      recorder: none
      optimiser: cma
      behaviour: slots
      reward: kick_slot_gated
      task: kick
      referee: penetration
      server: league
      sim: pybullet
      robot: nao0
      task_optimiser: kick_cma
      hydra/env: default
      hydra/callbacks: null
      hydra/job_logging: default
      hydra/hydra_logging: default
      hydra/hydra_help: default
      hydra/help: default
      hydra/sweeper: basic
      hydra/launcher: joblib
      hydra/output: default
  verbose: false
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
  beam_noise_xy: 0.0
  beam_noise_angle: 0.0
  noise_joint: 0.2
  noise_gyro: 0.0
  noise_acc: 0.0
  noise_frp: 0.0
  noise_command: 0.05
  blowup_speed: 50.0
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
reward:
  name: kick_slot_gated
behaviour:
  slots: 3
  symmetric: false
  profile: linear
  init_file: ../shared/fcp/behaviors/slot/r0/Kick_Motion.xml
  search_radius: 45.0
  delta_min: 0.04
  delta_max: 0.5
  search_all_joints: true
  file: null
optimiser:
  name: cma
  popsize: 16
  sigma0: 0.15
  seed: 1
  max_generations: 8
  max_wall_time: 0.0
  target_fitness: null
  trials: 4
  workers: 0
  checkpoint_every: 5
  summary_trials: 50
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
mode: run
seed: 0
resume: null
