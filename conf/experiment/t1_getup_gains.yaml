# @package _global_
# The T1's get-up, stage two: stage one's best (experiment=t1_getup: 295 generations from the back, 270
# from the front, no stand) refined with the PD gains searched beside its slots: at the arms' 20 N m/rad
# an arm gives its 18 N m only 0.9 rad off its target. task.fall=front with the front one's best.
defaults:
  - t1_getup              # everything as stage one, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_getup_back/best.xml  # stage one's best candidate (its gains recorded: 200, 5, 20, 1)
  search_radius: 60.0     # deg around its angles
  gains: {kp_legs: [100.0, 400.0], kd_legs: [1.0, 10.0], kp_rest: [10.0, 150.0], kd_rest: [0.2, 5.0]}  # N m/rad, N m s/rad
