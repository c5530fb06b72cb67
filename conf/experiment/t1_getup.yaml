# @package _global_
# The Booster T1's get-up on the league's 2026 world, by the dissertation's method (experiment=getup_a:
# 5 symmetric slots, CMA-ES, eq. 5.7, from scratch), searched on the lean world (the server's physics)
# and judged after on the real server (mode=evaluate sim=league). task.fall=front for the front one.
defaults:
  - getup_a               # everything as the NAO's Getup A, except:
  - override /robot: t1
  - override /noise@server: evaluation  # the evaluation's noise in the search (start moved and turned): a get-up that needs no luck
  - _self_
behaviour:
  delta_max: 0.8          # s per slot: a 31.6 kg robot moves slower than a 4.6 kg one (5 slots: at most 4 s)
optimiser:
  max_generations: 600    # the budget is the generations (the same command gives the same run)
  max_wall_time: 0.0      # no wall-time limit
