# @package _global_
# Getup A, fifth stage: the fourth's result fouls in about 1 of 180 noisy trials; here any
# penetration beyond resting overlap costs, and 16 trials per candidate see more rare events.
defaults:
  - getup_a_margin2       # everything as the fourth stage, except:
  - _self_
behaviour:
  init_file: experiments/getup/run_getup_a_margin2/result.xml   # the fourth stage's result
task:
  near_foul_depth: 0.0    # m: every mm of penetration beyond resting overlap costs...
  near_foul_penalty: 0.5  # ...0.5
optimiser:
  sigma0: 0.02            # in the +-10 deg box: about 0.4 deg (the fourth ended at 0.27)
  max_wall_time: 1200.0   # s: 20 minutes
  trials: 16              # noisy trials per candidate
