# @package _global_
# The T1's get-up, stage three: the get-ups made by hand (experiments/league/t1_getup_init.py: from the back
# through a crab, 200 of 200 on rcssservermj in 3.46 s; from the front a roll onto the back first, 5.26 s)
# refined by CMA-ES within 45 deg (the dissertation's eq. 6.5 box), eq. 5.7 paying for a faster stand
# (2 + 3/dt), their PD gains searched beside the slots. From the front: task.fall=front
# behaviour.init_file=experiments/league/t1_getup_front_init.xml behaviour.slots=13 behaviour.symmetric=false.
defaults:
  - t1_getup              # everything as stage one, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_getup_back_init.xml  # the hand-made get-up from the back (its gains recorded: 200, 5, 150, 3)
  search_radius: 45.0     # deg around its angles
  slots: 8                # the init's
  gains: {kp_legs: [100.0, 400.0], kd_legs: [1.0, 10.0], kp_rest: [50.0, 300.0], kd_rest: [1.0, 6.0]}  # N m/rad, N m s/rad
optimiser:
  sigma0: 0.08            # in the +-45 deg box: about 7 deg; the init stands in every trial, its neighbours should too
  max_generations: 300    # continued across sittings with resume=
  workers: 1              # one core: the other is the kick's search
