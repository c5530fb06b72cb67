hydra:
  run:
    dir: experiments/kick/run_walk_simspark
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
  callbacks:
    summarise:
      _target_: nao_lab.summarise.SummariseAtEnd
  output_subdir: .hydra/resumed-20261224-162933
  overrides:
    hydra:
    - hydra.run.dir=experiments/kick/run_walk_simspark
    - hydra.output_subdir=.hydra/resumed-20261224-162933
    - hydra.mode=RUN
    task:
    - resume=experiments/kick/run_walk_simspark
    - optimiser.max_wall_time=7800
  job:
    name: nao-lab
    chdir: null
    override_dirname: optimiser.max_wall_time=7800,resume=experiments/kick/run_walk_simspark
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
    cwd: /tmp/search
    config_sources:
    - path: hydra.conf
      schema: pkg
      provider: hydra
    - path: /tmp/search/conf
      schema: file
      provider: main
    - path: ''
      schema: structured
      provider: schema
    output_dir: /tmp/search/experiments/kick/run_walk_simspark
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
      sim: pybullet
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
