# @package _global_
# The T1's kick, stage three: stage two's best (experiment=t1_kick_upright, 400 generations: 28.4 m and "no
# fall" over 200 lean trials, but the roll-out then stepped the robot unwatched, and it falls 1.5-2 s after the
# kick: in every trial on the server) searched again with every cycle watched until the ball stops
# (conf/robot_task/t1_kick.yaml: rollout_distance 0).
defaults:
  - t1_kick_upright       # everything as stage two, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_kick_upright/best.xml  # stage two's best candidate (its gains recorded)
optimiser:
  max_generations: 600    # continued across sittings with resume=
