# @package _global_
# A refinement of kick_cma's kick with the get-up's margins: every foul of that kick came in a
# trial where it fell (5 of 14 falls in 200 trials), so here the torso's largest tilt costs in
# every trial and penetration beyond 1 mm costs per mm. (Started from FC Portugal's kick as
# kick_cma is, the margins kept the search among fouling kicks for 127 generations: see
# experiments/kick/README.md.)
defaults:
  - kick_cma              # everything as kick_cma (3 slots, all joints, eq. 6.3, noise), except:
  - _self_
behaviour:
  init_file: experiments/kick/best_kick_cma.xml  # kick_cma's result (before the contact fix)
  search_radius: 15.0     # deg around it: a refinement
task:
  near_foul_depth: 0.001  # m: penetration beyond 1 mm past resting overlap costs...
  near_foul_penalty: 0.2  # ...0.2 per mm (a 4 mm foul 0.6 on top of foul_penalty)
  sway_penalty: 0.1       # per radian of largest torso tilt: 40 deg costs 0.07, what 4 -> 6 m gains in eq. 6.3
optimiser:
  sigma0: 0.1             # in the +-15 deg box: about 3 deg
  max_wall_time: 2100.0   # s: 35 minutes
  trials: 6               # noisy trials per candidate (kick_cma: 4)
