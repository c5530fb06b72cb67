# The league server around the physics (rcssserver3d 0.7.3 in sync mode).
defaults:
  - /schema/server@_here_
action_delay: 1       # cycles from sending a speed command to its effect; the server's is 1 (fidelity_notes.md)
beam_noise_xy: 0.0    # m, std of the start position noise (server: 0.05 when its beam noise is on)
beam_noise_angle: 0.0 # deg, std of the start heading noise (server: 10 when on)
noise_joint: 0.0      # deg, std of joint-angle sensor noise (the server adds none)
noise_gyro: 0.0       # deg/s, std of gyroscope noise
noise_acc: 0.0        # m/s^2, std of accelerometer noise
noise_frp: 0.0        # N, std of foot force noise
noise_command: 0.0    # rad/s, std of noise on each realised speed command (the agent's imprecision)
blowup_speed: 50.0    # m/s; any body faster ends the episode with info.sim_failed (a blown-up simulation)
# the world's noise (sim=mujoco, pybullet): each trial's physics drawn afresh, so that a search cannot lean on
# one engine's exact masses, motors and contacts (conf/noise/world.yaml; README, "Searches that carry over")
noise_mass: 0.0       # std of log(each body's mass and inertia factor): 0.05 is about +-5% a body
noise_torque: 0.0     # std of log(each motor's maximum-torque factor)
noise_friction: 0.0   # std of log(the robot-ground grip factor), one a trial (the server's slip divided by it)
noise_softness: 0.0   # std of log(the robot-ground contact's softness (CFM) factor), one a trial (MuJoCo only)
noise_delay: 0.0      # probability that a trial's commands act one cycle later than the server's delay
