# @package _global_
# Getup A, seventh stage: the sixth from its result, now that the task moves to the after pose as
# a key frame (task.after_move=harmonised, the default since): the search sees the move it is
# judged with, and what is left is standing more often (99.1% of 2,600 fresh trials).
defaults:
  - getup_a_margin4       # everything as the sixth stage, except:
  - _self_
behaviour:
  init_file: experiments/getup/run_getup_a_margin4/result.xml   # the sixth stage's result (best_getup_a.xml)
optimiser:
  seed: 2                 # other noise draws than the sixth stage's
  max_wall_time: 3300.0   # s: 55 minutes
