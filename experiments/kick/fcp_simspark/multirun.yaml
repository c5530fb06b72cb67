hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: /work/main/experiments/kick/fcp_simspark
    subdir: r${robot.type_id}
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
  callbacks:
    summarise:
      _target_: nao_lab.summarise.SummariseAtEnd
  output_subdir: .hydra
  overrides:
    hydra:
    - hydra.sweep.dir=/work/main/experiments/kick/fcp_simspark
    - hydra.sweep.subdir=r${robot.type_id}
    - hydra.mode=MULTIRUN
    task:
    - mode=evaluate
    - experiment=fcp_kick_r0,fcp_kick_r1,fcp_kick_r2,fcp_kick_r3,fcp_kick_r4
    - evaluate.trials=25
    - sim=simspark
    - referee.penalty=off
  job:
    name: nao-lab
    chdir: null
    override_dirname: evaluate.trials=25,experiment=fcp_kick_r0,fcp_kick_r1,fcp_kick_r2,fcp_kick_r3,fcp_kick_r4,mode=evaluate,referee.penalty=off,sim=simspark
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
      experiment: null
      recorder: none
      optimiser: cma
      behaviour: slots
      task: getup
      referee: penetration
      noise@evaluate: evaluation
      server: league
      robot: nao0
      sim: simspark
      robot_search: nao0_getup_cma_slots
      robot_task: nao0_getup
      task_optimiser: getup_cma_slots
      reward: getup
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
  engine: simspark
  root: null
  start_timeout: 60.0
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
referee:
  mode: penetration
  tolerance: 0.004
  penalty: 'off'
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
  file: null
  name: slots
optimiser:
  name: cma
  popsize: 16
  sigma0: 0.04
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
  trials: 25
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
