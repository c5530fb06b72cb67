# @package _global_
# kick_cma_margin searched under the noise its kicks are judged by: the evaluation adds the
# beam's start noise (1 cm, 2 deg) to the search's, and kick_cma_margin's result, found
# without it, judged worse than where it started (experiments/kick/README.md).
defaults:
  - kick_cma_margin       # everything as kick_cma_margin (margins, init best_kick_cma.xml, 15 deg), except:
  - override /noise@server: evaluation  # the evaluation's noise during the search (conf/noise/evaluation.yaml)
  - _self_
optimiser:
  max_wall_time: 3600.0   # s: 60 minutes
  trials: 8               # noisy trials per candidate: a 7% fall seen about 0.5 times per candidate
