# The evaluation's noise and the world's: each trial's physics drawn afresh (masses, motors, the
# robot-ground grip and softness, an extra cycle of command delay), so that a search's result does
# not lean on one engine's exact physics and carries over to the league's server (issue 28;
# experiments/simspark/README.md measures what it buys). sim=mujoco takes all five; sim=pybullet
# all but the softness (its contacts are rigid).
defaults:
  - evaluation
  - _self_
noise_mass: 0.05        # std of log(mass factor) per body: about +-5%
noise_torque: 0.1       # std of log(torque factor) per motor: about +-10%
noise_friction: 0.3     # std of log(grip factor): the server's slip divided by 0.74-1.35 in 1 std
noise_softness: 0.5     # std of log(softness factor): the ground's CFM x 0.6-1.65 in 1 std
noise_delay: 0.2        # a fifth of the trials act on their commands one cycle later (2 cycles)
