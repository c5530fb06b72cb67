# @package _global_
# What robot=k1 task=getup adds (the robot and task's own settings, after the task and optimiser's):
# the Booster K1 gets up on the league's 2026 world, judged against its own standing head height.
behaviour:
  init_file: null         # search from the joint ranges (a NAO's get-up is no K1's: nao-lab refuses to play one on it)
  search_radius: 45.0     # deg around an init_file's angles, if one is given (eq. 6.5)
  delta_max: 1.0          # s per slot
optimiser:
  sigma0: 0.3             # in the unit box: a search from the ranges, not the pair file's refinement (0.04)
task:
  after_pose: bent_knees  # the K1's ready stance (knees bent 30 deg, arms down), held once the behaviour is over
  stand_tolerance: 0.05   # m below the ready stance's head height (about 0.85 m) that still counts as standing
  time_floor: 0.0         # s: the dissertation's equations (the NAO's pair file floors them at 1.5 s)
