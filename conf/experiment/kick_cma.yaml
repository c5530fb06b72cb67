# @package _global_
# The dissertation's CMA-ES kick (Table 6.1): 3 slots over all 20 joints, no symmetry, started
# from FC Portugal's Kick_Motion (2 slots; the third starts as a hold) within 45 degrees (eq. 6.5),
# slot-gated fitness (eq. 6.3), falls and fouls penalised. Type 0.
defaults:
  - /noise@server: unbeamed  # the evaluation's sensor and command noise in the search, no start noise
  - override /task: kick
  - override /reward: kick_slot_gated
  - override /optimiser: cma
behaviour:
  init_file: ../shared/fcp/behaviors/slot/r0/Kick_Motion.xml  # FC Portugal's kick (GPL-3 data, read in place)
  slots: 3                  # Table 6.1: 3 slots (the init's 2 plus one)
  symmetric: false          # a kick is one-sided
  search_all_joints: true   # all 20 joints per slot; unlisted ones centred on the target they carry
  search_radius: 45.0       # deg around the init (eq. 6.5)
  profile: linear           # FC Portugal's slot engine, which the init was tuned for
  delta_min: 0.04           # s, two cycles
  delta_max: 0.5            # s per slot
task:
  ball_noise: 0.01          # m per axis: the walk up to the ball is never exact
optimiser:
  sigma0: 0.15              # in the +-45 deg box: about 13 deg
  max_generations: 100000   # run on wall time
  max_wall_time: 3600.0     # s: 60 minutes
  trials: 4                 # noisy trials per candidate
