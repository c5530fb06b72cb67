# @package _global_
# The dissertation's Getup A: 5 slots, left/right symmetric, CMA-ES, eq. 5.7; long run.
defaults:
  - override /task: getup
  - override /reward: getup_discounted
  - override /optimiser: cma
behaviour:
  init_file: null       # from scratch (the default run refines the committed get-up: conf/task_optimiser)
  slots: 5              # Table 5.1: 5 slots
  symmetric: true       # 10 joints + delta per slot
  delta_max: 0.5        # s per slot: 5 slots stay under 2.5 s (the dissertation's best took 1.715 s)
task:
  still_time: 0.5       # s lying still after the behaviour ends a failed episode (saves simulation)
optimiser:
  max_generations: 100000   # run on wall time
  max_wall_time: 4200.0     # s: 70 minutes
  trials: 2                 # noisy trials per candidate
server:
  noise_command: 0.05   # rad/s of command noise during the search: optima must not need luck
  noise_joint: 0.2      # deg of joint-sensor noise (the agent's view)
