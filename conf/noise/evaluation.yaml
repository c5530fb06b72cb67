# The evaluation's noise: what mode=evaluate and a run's summary trials play under (noise@evaluate),
# and what a search plays under when its result must not need luck (an experiment's /noise@server).
beam_noise_xy: 0.01     # m, start position noise of each trial
beam_noise_angle: 2.0   # deg, start heading noise
noise_joint: 0.2        # deg, joint-sensor noise (what the agent's controller sees)
noise_command: 0.05     # rad/s, noise on each realised speed command
# the world's noise (conf/server/league.yaml documents each): none, an evaluation plays the engine as it is
noise_mass: 0.0         # masses as built
noise_torque: 0.0       # motors as built
noise_friction: 0.0     # the ground's grip as built
noise_softness: 0.0     # the ground's softness as built
noise_delay: 0.0        # the server's delay, every trial
