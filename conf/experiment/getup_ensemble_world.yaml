# @package _global_
# Getup, stage two on two engines and under the world's noise (experiment=getup_ensemble with
# conf/noise/world.yaml): every trial on MuJoCo or pybullet, its masses, motors, grip and delay drawn.
defaults:
  - getup_ensemble
  - override /noise@server: world
  - _self_
server:
  noise_softness: 0.0     # pybullet's contacts are rigid: no softness to perturb (the other four as world.yaml)
