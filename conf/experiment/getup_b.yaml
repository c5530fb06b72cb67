# @package _global_
# The dissertation's Getup B: 10 slots, no symmetry assumed, CMA-ES, eq. 5.7; long run.
defaults:
  - override /task: getup
  - override /reward: getup_discounted
  - override /optimiser: cma
behaviour:
  init_file: null       # from scratch (the default run refines the committed get-up: conf/task_optimiser)
  slots: 10             # Table 5.1: 10 slots
  symmetric: false      # 20 joints + delta per slot
  delta_max: 0.3        # s per slot: 10 slots stay under 3 s (the dissertation's best took 1.858 s)
task:
  still_time: 0.5       # s lying still after the behaviour ends a failed episode
optimiser:
  max_generations: 100000   # run on wall time
  max_wall_time: 4200.0     # s: 70 minutes
  trials: 2                 # noisy trials per candidate
server:
  noise_command: 0.05   # rad/s of command noise during the search
  noise_joint: 0.2      # deg of joint-sensor noise
