# @package _global_
# A NAO get-up's last stage searched with the league's own server in the loop (sim=simspark: rcssserver3d,
# one per worker): CMA-ES around a get-up made on another engine, with the margins and noise of the MuJoCo
# stage two (experiment=getup_mujoco_margin), each candidate judged where it must work. The MuJoCo back
# get-up (run_mujoco_back_margin: 94% of 1,000 noisy trials on MuJoCo) rises to a head height of 0.52-0.54 m
# on the server and falls back in 16 of 16 starts. Needs `make simspark`.
# behaviour.init_file=<the get-up to carry over> and task.fall as it was made.
defaults:
  - getup_mujoco_margin   # everything as the MuJoCo stage two, except:
  - override /sim: simspark
  - _self_
task:
  time_floor: 1.2         # s: the MuJoCo back get-up stands at 1.26 s there; a carried-over one should not be slower
optimiser:
  max_generations: 60     # about 40 minutes on 2 cores (a server trial takes about 0.6 s of a core)
  workers: 2              # one server each
