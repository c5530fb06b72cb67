# @package _global_
# Stage three of the MuJoCo kick: best_kick.xml (kick_mujoco_linear's, 2.87 m standing on
# the league server) with a fourth slot to search (starting as a hold of its last) and a metre
# worth 0.2, under the same noise and touch rule (experiments/kick/README.md).
defaults:
  - kick_mujoco_linear    # the fitted contact, the right foot's touch only, the evaluation's noise; except:
  - _self_
behaviour:
  init_file: experiments/kick/best_kick.xml  # the kick that transfers to the server
  slots: 4                # its 3 plus a copy of its last
  search_radius: 25.0     # deg around it
reward:
  linear_weight: 0.2      # fitness per metre of dx - |dy| on top of eq. 6.3
optimiser:
  sigma0: 0.2             # in the +-25 deg box: about 5 deg
  max_wall_time: 3600.0   # s: 60 minutes
