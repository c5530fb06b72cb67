# The evaluation's noise without the start's: the sensors and the commands as noisy, the robot
# placed exactly (the searches of getup_a, getup_b and kick_cma).
defaults:
  - evaluation
  - _self_
beam_noise_xy: 0.0      # m: no start position noise
beam_noise_angle: 0.0   # deg: no start heading noise
