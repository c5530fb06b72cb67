# @package _global_
# The walk-in kick's second stage (issue 29): as experiment=kick_walk_mujoco, from its result, with eq. 6.3
# plus a tenth per metre (reward=kick_gated_linear): the first stage's eq. 6.3 bought safety with distance
# (a 0.3 m tap in the last slot: 1 + 0.3^2/256 against a fall's 0.5), as the standing kicks' did.
defaults:
  - kick_walk_mujoco      # everything as the first stage, except:
  - override /reward: kick_gated_linear
  - _self_
behaviour:
  init_file: experiments/kick/run_walk_mujoco/result.xml  # the first stage's (its switch recorded in it: the start)
  switch:                 # the switch, searched with the slots
    distance: [0.0, 0.3]  # m of the ball's gap ahead of its kick place
    phase: [0.0, 1.0]     # share of the stride
    slow: [0.0, 1.2]      # m before it over which the steps shrink
    pace: [0.0, 0.6]      # the share of the gait's step left at the switch
optimiser:
  max_wall_time: 1800.0   # s: 30 minutes
