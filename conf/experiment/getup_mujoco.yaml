# @package _global_
# Getup A on MuJoCo (sim=mujoco: the server's contact law at the server's step): the dissertation's
# 5-slot symmetric search from scratch, as experiment=getup_a, on a generation budget (the same
# command gives the same run). task.fall=front for the front get-up. Stage two: getup_mujoco_margin.
defaults:
  - getup_a               # everything as the pybullet Getup A, except:
  - override /sim: mujoco
  - _self_
optimiser:
  max_generations: 1200   # about 18 minutes on 2 cores
  max_wall_time: 0.0      # no wall-time limit: the budget is the generations
