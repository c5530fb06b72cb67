# @package _global_
# Judge a get-up as FC Portugal does on the league server (simspark_traces' getup procedure): the
# fall, its Get_Up state 0 (Zero until calm), its slot engine (linear), then its Zero_Bent_Knees
# pose reached its way, then standing or not (head at ZBK height), under the server's own
# self-collision test. `nao-lab mode=evaluate experiment=fcp_getup robot=nao2 task.fall=front` plays
# FC Portugal's own file for that type and side (experiments/getup/evaluate_fcp.sh: all of them, one grid).
defaults:
  - override /referee: simspark
task:
  start: fall_zero          # the fall, then FC Portugal's Get_Up state 0: its Zero pose until reached and calm
  after_pose: bent_knees    # FC Portugal's get-up ends in its Zero_Bent_Knees...
  after_move: fcp           # ...reached as its poses are: all joints paced to arrive together
  standing_height: 0.507    # m, the head in Zero_Bent_Knees (server: 0.507 for type 0)
  stand_tolerance: 0.03     # m below it that still counts as standing
  time_floor: 0.0           # eq. 5.7 as it is (the default run sets a floor: conf/task_optimiser)
behaviour:
  file: ../shared/fcp/behaviors/slot/r${robot.type_id}/Get_Up_${nao_lab.title:${task.fall}}.xml  # FC Portugal's get-up for this type and fall (GPL-3 data, read in place)
  profile: linear           # FC Portugal's slot engine
  init_file: null           # (a search's start: none here)
  search_radius: 45.0       # (likewise)
  delta_max: 1.0            # (likewise)
optimiser:
  sigma0: 0.25              # (a search's step: none here)
server:                     # (the search's noise; mode=evaluate plays with evaluate.*'s)
  beam_noise_xy: 0.0        # m
  beam_noise_angle: 0.0     # deg
  noise_command: 0.0        # rad/s
  noise_joint: 0.0          # deg
