# @package _global_
# The Booster T1's kick on the league's 2026 world, by the dissertation's method (experiment=kick_cma: slots
# over every joint, no symmetry, eq. 6.3, within 45 deg of an initial solution), searched on the lean world
# under the evaluation's noise and judged after on it over 200 fresh trials. The initial solution is a kick
# made by hand (experiments/league/t1_kick_init.py: 9.5 m, 26 deg right, falls), as FC Portugal's was the NAO's.
defaults:
  - kick_cma              # everything as the NAO's CMA-ES kick, except:
  - override /robot: t1
  - override /noise@server: evaluation  # the evaluation's noise in the search (start moved and turned, ball 1 cm)
  - _self_
behaviour:
  init_file: experiments/league/t1_kick_init.xml  # the hand-made kick (its gains recorded: 200, 5, 20, 1)
  slots: 4                # the init's: weight shift, draw back, swing, knee straightened into the ball
  profile: sinusoidal     # the dissertation's interpolation (FC Portugal's linear engine was the NAO init's)
  delta_max: 0.6          # s per slot: a 31.6 kg robot's swing is slower than a 4.6 kg one's
  gains: {kp_legs: [100.0, 400.0], kd_legs: [1.0, 10.0]}  # N m/rad, N m s/rad: the legs' PD gains searched with the slots
task:
  touch_by: kicking_foot  # only the right foot's first touch is a kick
optimiser:
  max_generations: 400    # the budget is the generations (the same command gives the same run)
  max_wall_time: 0.0      # no wall-time limit
