hydra:
  run:
    dir: experiments/ppo/attempt_curriculum
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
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
  mode: RUN
  searchpath: []
  callbacks: {}
  output_subdir: .hydra
  overrides:
    hydra:
    - hydra.run.dir=experiments/ppo/attempt_curriculum
    - hydra.mode=RUN
    task:
    - optimiser=ppo
    - sim=mujoco
    - task.fall=either
    - optimiser.workers=1
    - optimiser.envs_per_worker=16
    - optimiser.eval_every=25
    - optimiser.checkpoint_every=25
    - optimiser.action_mode=delta
    - optimiser.delta_max=7
    - optimiser.observe_action=true
    - optimiser.init_log_std=-1.5
    - reward=getup_height
    - reward.stand_to_timeout=true
    - task.extra_starts=[half_crouching,crouching]
    - task.extra_share=0.5
    - referee.penalty=record
    - optimiser.init_policy=experiments/ppo/attempt_half_crouch_no_freeze/checkpoint.pt
    - optimiser.total_frames=300000
  job:
    name: nao-lab
    chdir: null
    override_dirname: optimiser.action_mode=delta,optimiser.checkpoint_every=25,optimiser.delta_max=7,optimiser.envs_per_worker=16,optimiser.eval_every=25,optimiser.init_log_std=-1.5,optimiser.init_policy=experiments/ppo/attempt_half_crouch_no_freeze/checkpoint.pt,optimiser.observe_action=true,optimiser.total_frames=300000,optimiser.workers=1,optimiser=ppo,referee.penalty=record,reward.stand_to_timeout=true,reward=getup_height,sim=mujoco,task.extra_share=0.5,task.extra_starts=[half_crouching,crouching],task.fall=either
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
    - path: /work/wt2/conf
      schema: file
      provider: main
    - path: ''
      schema: structured
      provider: schema
    output_dir: /work/main/experiments/ppo/attempt_curriculum
    choices:
      experiment: null
      recorder: none
      optimiser: ppo
      behaviour: slots
      reward: getup_height
      task: getup
      referee: penetration
      server: league
      sim: mujoco
      robot: nao0
      task_optimiser: getup_ppo_slots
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
