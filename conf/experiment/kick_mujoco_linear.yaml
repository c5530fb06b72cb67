# @package _global_
# kick_mujoco with eq. 6.3 plus a linear distance term (reward=kick_gated_linear, 0.1 per metre):
# does a metre that keeps its worth at short range buy distance without falls?
defaults:
  - kick_mujoco           # everything as kick_mujoco, except the reward:
  - override /reward: kick_gated_linear
  - _self_
