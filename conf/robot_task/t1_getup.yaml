# @package _global_
# What robot=t1 task=getup adds to the task (after the task and optimiser's files; conf/robot_search has its
# slot search's own):
# the Booster T1 gets up on the league's 2026 world, judged against its own standing head height.
task:
  after_pose: bent_knees  # the T1's ready stance (knees bent 30 deg, arms down), held once the behaviour is over
  stand_tolerance: 0.05   # m below the ready stance's head height (about 1.0 m) that still counts as standing
  stand_ceiling: 0.05     # m above it: a head higher is a robot in the air (a search found get-ups that jump 30 cm and land)
  time_floor: 0.0         # s: the dissertation's equations (the NAO's pair file floors them at 1.5 s)
