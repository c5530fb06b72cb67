# @package _global_
# Stage two of the MuJoCo kick: kick_mujoco_linear's result refined with a metre worth more
# (0.3: a fall costs what 1.7 m gains), both cores, 35 minutes (experiments/kick/README.md).
defaults:
  - kick_mujoco_linear    # the fitted contact, the right foot's touch only, the evaluation's noise; except:
  - _self_
behaviour:
  init_file: experiments/kick/run_kick_mujoco_linear/result.xml  # stage one's kick
  search_radius: 20.0     # deg around it
reward:
  linear_weight: 0.3      # fitness per metre of dx - |dy| on top of eq. 6.3
optimiser:
  sigma0: 0.2             # in the +-20 deg box: about 4 deg
  max_wall_time: 2100.0   # s: 35 minutes
  workers: 2              # both cores: the only run
