# @package _global_
# The dissertation's Getup B: 10 slots, no symmetry assumed, CMA-ES, eq. 5.7; long run.
defaults:
  - override /task: getup
  - override /reward: getup_discounted
  - override /optimiser: cma
behaviour:
  slots: 10             # Table 5.1: 10 slots
  symmetric: false      # 20 joints + delta per slot
optimiser:
  max_generations: 100000   # run on wall time
  max_wall_time: 4500.0     # s: 75 minutes
  trials: 3                 # noisy trials per candidate
server:
  noise_command: 0.05   # rad/s of command noise during the search
  noise_joint: 0.2      # deg of joint-sensor noise
