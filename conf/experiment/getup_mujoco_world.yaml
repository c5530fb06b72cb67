# @package _global_
# Getup on MuJoCo, stage two under the world's noise: the MuJoCo stage two (experiment=getup_mujoco_margin)
# with each trial's physics drawn afresh (conf/noise/world.yaml: masses, motor torques, the ground's grip
# and softness, an extra cycle of delay), so that the result cannot lean on MuJoCo's exact physics.
# The question it answers (issue 28): does a get-up searched so stand on the league's server
# (sim=simspark) without the server in the loop, and at what cost? The MuJoCo back get-up searched
# without it (run_mujoco_back_margin) stands on the server in 0 of 16 starts.
# behaviour.init_file=<the get-up to start from> and task.fall as it was made.
defaults:
  - getup_mujoco_margin   # everything as the MuJoCo stage two, except:
  - override /noise@server: world
  - _self_
