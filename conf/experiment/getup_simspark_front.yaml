# @package _global_
# The MuJoCo front get-up's last stage on the league's own server (as experiment=getup_simspark, from the
# back): run_mujoco_front_margin stands from 16 of 16 varied starts there, in 1.36 s, but in 92.5% of 200
# noisy trials (on MuJoCo: 92.0% of 1,000). Needs `make simspark`.
defaults:
  - getup_simspark        # everything as the back one's, except:
  - _self_
behaviour:
  init_file: experiments/getup/run_mujoco_front_margin/result.xml  # the committed MuJoCo front get-up
task:
  fall: front             # the fall it was made for
  time_floor: 1.3         # s: it stands at 1.36 s there; no slower
optimiser:
  max_generations: 40     # about 27 minutes on 2 cores
