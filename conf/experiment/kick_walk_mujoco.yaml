# @package _global_
# The walk-in kick on MuJoCo (issue 29): the dissertation's setup, "the agent walks to the ball using FC
# Portugal's walking controllers, then tries to shoot the ball as far away as possible". The robot starts
# 1-2 m behind the ball and walks to it with the committed walk (experiments/walk/best_gait.xml); the
# kick's 3 slots (Table 6.1) take over at a ball gap and a phase of the stride that are searched with
# them, with the stretch before it over which the walk slows (behaviour.switch, recorded in the result as
# task.switch_distance, task.switch_phase and task.switch_slow).
# Eq. 6.3, MuJoCo's ball contact fitted to the server's, the evaluation's noise during the search.
defaults:
  - kick_mujoco           # 3 slots, all joints, linear profile, falls and fouls penalised, eq. 6.3; except:
  - _self_
behaviour:
  init_file: experiments/kick/best_kick.xml  # the committed MuJoCo kick, made standing: the walk's pose differs
  search_radius: 45.0     # deg around it (eq. 6.5): room for a swing from the walk
  switch:                 # the switch from the walk to the slots, searched with them
    distance: [0.0, 0.3]  # m of the ball's gap ahead of its kick place
    phase: [0.0, 1.0]     # share of the stride
    slow: [0.0, 1.2]      # m before it over which the steps shrink (full pace into the committed kick fells it)
task:
  approach: walk          # walk to the ball, then kick
  approach_distance: [1.0, 2.0]  # m: the issue's start 1-2 m away, drawn per trial
optimiser:
  sigma0: 0.2             # in the unit box: about 18 deg of the +-45 deg box, 6 cm of the switch's gap
  max_wall_time: 2400.0   # s: 40 minutes
  trials: 8               # noisy trials per candidate
  workers: 0              # both cores
