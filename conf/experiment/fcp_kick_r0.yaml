# @package _global_
# experiment=fcp_kick for robot type 0: the ball where the server trace r0_kick's trainer put it.
defaults:
  - fcp_kick
  - override /robot: nao0
task:
  ball_offset: [0.1682,-0.0525]  # m from the right foot's centre (the trace's offset from the head, through this type's stance)
