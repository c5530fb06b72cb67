# @package _global_
# The CMA-ES kick (kick_cma) with the get-up's margins: every foul of the committed kick came in
# a trial where it fell (5 of 14 falls in 200 trials), so here the torso's largest tilt costs in
# every trial and penetration beyond 1 mm costs per mm; 6 trials per candidate (kick_cma: 4).
defaults:
  - kick_cma              # everything as kick_cma (FC Portugal's kick, 3 slots, 45 deg, eq. 6.3), except:
  - _self_
task:
  near_foul_depth: 0.001  # m: penetration beyond 1 mm past resting overlap costs...
  near_foul_penalty: 0.2  # ...0.2 per mm (a 4 mm foul 0.6 on top of foul_penalty)
  sway_penalty: 0.1       # per radian of largest torso tilt: 40 deg costs 0.07, what 4 -> 6 m gains in eq. 6.3
optimiser:
  trials: 6               # noisy trials per candidate
