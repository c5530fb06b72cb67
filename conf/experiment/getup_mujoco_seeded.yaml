# @package _global_
# Getup A on MuJoCo from an initial solution, as the dissertation searched (within 45 degrees of
# it): the committed pybullet get-up, so the search starts from what transfers and adapts it to
# the server's contact law. (From scratch, seed 1, the back search sat on a plateau, fitness 1.57,
# every candidate lying, for 454 generations: run_mujoco_back_scratch.)
defaults:
  - getup_mujoco          # everything as the from-scratch search, except:
  - _self_
behaviour:
  init_file: experiments/getup/best_getup_a.xml   # the committed pybullet get-up (back fall)
  search_radius: 45.0     # deg around it, the dissertation's
optimiser:
  max_generations: 400    # about 8 minutes on 2 cores
