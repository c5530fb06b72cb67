# @package _global_
# The walk-in kick's third stage (issue 29): stage 2's result (its first 30 minutes: 0.92 m over 1,000 noisy
# MuJoCo trials, falls 35%) with a fourth slot to search (starting as a hold of its last: room for a swing
# of the kick's own after the walk's last step) and a metre worth 0.2, as the standing kick's stage three.
defaults:
  - kick_walk_mujoco_linear  # everything as the second stage, except:
  - _self_
behaviour:
  init_file: experiments/kick/walk_in_mujoco_stage2_30min.xml  # stage 2's result after its first 30 minutes (the run went on with resume=)
  slots: 4                # its 3 plus a copy of its last
reward:
  linear_weight: 0.2      # fitness per metre of dx - |dy| on top of eq. 6.3 (a fall's 0.5 = 2.5 m)
optimiser:
  max_wall_time: 3000.0   # s: 50 minutes
  workers: 1              # one core: stage 2's resume has the other
