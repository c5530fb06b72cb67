# @package _global_
# The Booster K1's get-up on the league's 2026 world: the T1's search (experiment=t1_getup) on the smaller
# robot (19.7 kg against 31.6, arms of 14 N m against 18), its PD gains searched with the slots from the
# start (the T1's, from 20 N m/rad arms, found no stand). task.fall=front for the front one.
defaults:
  - t1_getup              # everything as the T1's, except:
  - override /robot: k1
  - _self_
behaviour:
  gains: {kp_legs: [50.0, 300.0], kd_legs: [0.5, 8.0], kp_rest: [5.0, 100.0], kd_rest: [0.1, 4.0]}  # N m/rad, N m s/rad
