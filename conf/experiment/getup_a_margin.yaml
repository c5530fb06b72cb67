# @package _global_
# Getup A, third stage: CMA-ES around stage two's result, paying for margins as well as for
# falls. Stage two's get-up failed in 5-8% of noisy trials in two ways: it fell back mid-rise
# (mostly after a foul froze a limb) or stood wobbling (torso 5-18 deg off vertical) and fell
# forward after the 0.5 s hold; more trials alone (stage three) did not move it, because
# success counts are too coarse once most trials stand. So: a 1 s hold, a cost per mm of
# penetration beyond 2 mm (the rule fouls at 4) and per radian of sway while standing, and a
# later time floor that lets the search slow down for them.
defaults:
  - /noise@server: evaluation  # the evaluation's noise during the search (conf/noise/evaluation.yaml)
  - override /task: getup
  - override /reward: getup_discounted
  - override /optimiser: cma
behaviour:
  init_file: experiments/getup/best_getup_a_robust.xml   # stage two's result (5 slots; run_getup_a_robust/result.xml)
  search_radius: 20.0   # deg around it
  symmetric: true       # as before: 10 joints + delta per slot
  delta_max: 0.5        # s per slot
task:
  still_time: 0.5         # s lying still after the behaviour ends a failed episode (saves simulation)
  stand_hold: 1.0         # s standing to count: stage two's late falls (after 0.5 s) count as falls here
  time_floor: 1.5         # s: faster stands earn no more (the target is 1.715 s)
  foul_penalty: 1.0       # fitness lost per foul
  near_foul_depth: 0.002  # m: penetration beyond 2 mm costs...
  near_foul_penalty: 0.2  # ...0.2 per mm (a 4 mm near-foul 0.4)
  sway_penalty: 1.0       # per radian of torso tilt while held standing (10 deg: 0.17)
optimiser:
  sigma0: 0.08              # in the +-20 deg box: about 3.2 deg
  max_generations: 100000   # run on wall time
  max_wall_time: 3600.0     # s: 60 minutes
  trials: 8                 # noisy trials per candidate
  options:
    tolfunhist: 0           # the floor flattens the best fitness; do not stop on it
