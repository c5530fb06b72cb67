# @package _global_
# What task=getup optimiser=cma (the default, `make run`) adds: refine nao-lab's committed get-up
# rather than search from nothing, so that a short run ends with a get-up that stands. From
# scratch the search needs about an hour (experiment=getup_a, which sets behaviour.init_file: null).
behaviour:
  init_file: experiments/getup/best_getup_a.xml  # the committed get-up (99.1% of 2,600 noisy trials, experiments/getup)
  search_radius: 10.0     # deg around it
  delta_max: 0.5          # s per slot, as the search that made it (the box of the deltas does not shrink with the radius)
optimiser:
  sigma0: 0.04            # in the unit box: steps of about 0.8 deg and 0.018 s (0.25 dropped its population's stands to 10-40%)
task:
  time_floor: 1.5         # s: a faster stand earns no more, so the search cannot buy speed with falls
server:                   # the evaluation's noise during the search, so that the result does not need luck (its
                          # values, not conf/noise's group: a pair's file may not choose a group; experiments do)
  beam_noise_xy: ${evaluate.beam_noise_xy}  # m, start position noise
  beam_noise_angle: ${evaluate.beam_noise_angle}  # deg, start heading noise
  noise_command: ${evaluate.noise_command}  # rad/s on every realised speed command
  noise_joint: ${evaluate.noise_joint}  # deg of joint-sensor noise (the agent's view)
