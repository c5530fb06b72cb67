# @package _global_
# Getup A, second stage: CMA-ES around the first stage's pycma mean, judged under the full
# evaluation noise with more trials and a time floor, so the search pays for every fall and
# not for speed (the first stage's 2 trials let lucky candidates through: 63-81% success).
defaults:
  - /noise@server: evaluation  # the evaluation's noise during the search (conf/noise/evaluation.yaml)
  - override /task: getup
  - override /reward: getup_discounted
  - override /optimiser: cma
behaviour:
  init_file: experiments/getup/run_getup_a/favourite.xml   # stage one's result (5 slots)
  search_radius: 15.0   # deg around it: a refinement, not a new search
  symmetric: true       # as stage one: 10 joints + delta per slot
  delta_max: 0.5        # s per slot, as stage one
task:
  still_time: 0.5       # s lying still after the behaviour ends a failed episode (saves simulation)
  time_floor: 1.3       # s: faster stands earn no more, so the search buys success rate (without it, it bought speed: 0.91 s, 76%)
optimiser:
  sigma0: 0.08              # in the +-15 deg box: about 2.4 deg (6 deg dropped success to 10-20%)
  max_generations: 100000   # run on wall time
  max_wall_time: 2400.0     # s: 40 minutes
  trials: 8                 # noisy trials per candidate: a 1-in-8 fall costs the mean ~0.3
