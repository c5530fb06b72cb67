# @package _global_
# experiment=fcp_kick for robot type 1: the ball where the server trace r1_kick's trainer put it.
defaults:
  - fcp_kick
  - override /robot: nao1
task:
  ball_offset: [0.1757,-0.055]  # m from the right foot's centre (the trace's offset from the head, through this type's stance)
