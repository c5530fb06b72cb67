# @package _global_
# FC Portugal's Kick_Motion played as the league-server trace started it (simspark_traces' r<N>_kick):
# Zero_Bent_Knees, a 0.6 s wait, its linear slot engine. The ball's place differs per robot type:
# experiment=fcp_kick_r0 .. fcp_kick_r4 (experiments/kick/evaluate_fcp.py runs them as one grid).
defaults:
  - override /task: kick
behaviour:
  file: ../shared/fcp/behaviors/slot/r${robot.type_id}/Kick_Motion.xml  # FC Portugal's kick for this type (GPL-3 data, read in place)
  profile: linear           # FC Portugal's slot engine
task:
  settle_time: 0.6          # s in the stance before the kick, as the trace's agent waited
