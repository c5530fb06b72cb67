# @package _global_
# Getup A, sixth stage: the fifth for an hour. Every foul of the fourth stage's result (6 in
# 1000 trials) came in a trial that fell back mid-rise, none in a trial that stood, so what is
# left is standing more often: 20 trials per candidate see a 1% fall as often as 0.2 per candidate.
defaults:
  - getup_a_margin3       # everything as the fifth stage, except:
  - _self_
behaviour:
  init_file: experiments/getup/run_getup_a_margin3/result.xml   # the fifth stage's result
optimiser:
  sigma0: 0.015           # in the +-10 deg box: about 0.3 deg, where the fifth ended
  max_wall_time: 3900.0   # s: 65 minutes
  trials: 20              # noisy trials per candidate
