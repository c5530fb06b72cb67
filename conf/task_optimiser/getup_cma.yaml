# @package _global_
# What task=getup optimiser=cma (the default, `make run`) adds: refine nao-lab's committed get-up
# rather than search from nothing, so that a short run ends with a get-up that stands. From
# scratch the search needs about an hour (experiment=getup_a, which sets behaviour.init_file: null).
behaviour:
  init_file: experiments/getup/best_getup_a.xml  # the committed get-up (99.1% of 2,600 noisy trials, experiments/getup)
  search_radius: 5.0      # deg around it: with optimiser.sigma0 0.25, steps of about 2.5 deg
server:                   # noise during the search, so that the result does not need luck
  noise_command: 0.05     # rad/s on every realised speed command
  noise_joint: 0.2        # deg of joint-sensor noise (the agent's view)
