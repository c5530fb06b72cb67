# @package _global_
# Getup A, fourth stage: a refinement of the third (getup_a_margin) that weighs the last fouls
# more. Its result stood in 97-100% of fresh noisy trials with a foul in 0-3% of them; here
# penetration beyond 1 mm costs 0.5 per mm, and 12 trials per candidate see the rare falls.
defaults:
  - getup_a_margin        # everything as the third stage, except:
  - _self_
behaviour:
  init_file: experiments/getup/run_getup_a_margin/result.xml   # the third stage's result
  search_radius: 10.0     # deg around it: a refinement
task:
  near_foul_depth: 0.001  # m: penetration beyond 1 mm costs...
  near_foul_penalty: 0.5  # ...0.5 per mm (a 4 mm foul 1.5 on top of foul_penalty)
optimiser:
  sigma0: 0.035           # in the +-10 deg box: about 0.7 deg, where the third stage ended (1.2 deg dropped the population to 75%)
  max_wall_time: 2700.0   # s: 45 minutes
  trials: 12              # noisy trials per candidate
