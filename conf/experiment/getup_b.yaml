# @package _global_
# The dissertation's Getup B: 10 slots, no symmetry assumed, CMA-ES, eq. 5.7; long run.
defaults:
  - /noise@server: unbeamed  # the evaluation's sensor and command noise in the search, no start noise
  - override /task: getup
  - override /reward: getup_discounted
  - override /optimiser: cma
behaviour:
  init_file: null       # from scratch (the default run refines the committed get-up: conf/task_optimiser)
  search_radius: 45.0   # deg (unused without an init_file; set, so that the default run's 3 does not show here)
  slots: 10             # Table 5.1: 10 slots
  symmetric: false      # 20 joints + delta per slot
  delta_max: 0.3        # s per slot: 10 slots stay under 3 s (the dissertation's best took 1.858 s)
task:
  time_floor: 0.0       # the dissertation's equations as they are (the default run sets a floor: conf/task_optimiser)
  still_time: 0.5       # s lying still after the behaviour ends a failed episode
optimiser:
  sigma0: 0.25              # in the unit box of the joint ranges (the default run's 0.04 refines)
  max_generations: 100000   # run on wall time
  max_wall_time: 4200.0     # s: 70 minutes
  trials: 2                 # noisy trials per candidate
