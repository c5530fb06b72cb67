# @package _global_
# experiment=fcp_kick for robot type 3: the ball where the server trace r3_kick's trainer put it.
defaults:
  - fcp_kick
  - override /robot: nao3
task:
  ball_offset: [0.1732,-0.0445]  # m from the right foot's centre (the trace's offset from the head, through this type's stance)
