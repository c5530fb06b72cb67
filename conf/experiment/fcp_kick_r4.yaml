# @package _global_
# experiment=fcp_kick for robot type 4: the ball where the server trace r4_kick's trainer put it.
defaults:
  - fcp_kick
  - override /robot: nao4
task:
  ball_offset: [0.1909,-0.02]  # m from the right foot's centre (the trace's offset from the head, through this type's stance)
