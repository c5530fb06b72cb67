# @package _global_
# The kick searched on MuJoCo with the ball-robot contact fitted to the server's shots
# (conf/sim/mujoco.yaml; issue 15), under the evaluation's noise (beam 1 cm / 2 deg, ball 1 cm,
# command 0.05 rad/s, joint 0.2 deg), counting only the kicking (right) foot's touch: a ball
# first met by the support foot, as when the robot falls onto it, scores nothing. Eq. 6.3.
defaults:
  - kick_cma              # 3 slots, all joints, linear profile, falls and fouls penalised; except:
  - override /sim: mujoco
  - override /noise@server: evaluation  # the evaluation's noise during the search (conf/noise/evaluation.yaml)
  - _self_
behaviour:
  init_file: experiments/kick/best_kick_cma.xml  # the longest pybullet kick (right foot, in the return to the stance)
  search_radius: 30.0     # deg around it: room for a new swing on the new contact
task:
  touch_by: kicking_foot  # only the right foot's first touch is a kick
optimiser:
  sigma0: 0.2             # in the +-30 deg box: about 6 deg
  max_wall_time: 3600.0   # s: 60 minutes
  trials: 8               # noisy trials per candidate
  workers: 1              # one core each: the eq. 6.3 and the linear-distance runs side by side
