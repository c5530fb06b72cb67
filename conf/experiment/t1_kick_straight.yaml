# @package _global_
# The T1's kick, stage four: stage three's best (experiment=t1_kick_standing, 208 generations: 9.22 m and no
# fall over 200 trials on rcssservermj, but 34 deg left) searched again for a straight kick. Eq. 6.3's
# -dy^2/256 costs that kick 0.16, less than the sway it would risk to turn; kick_gated_linear pays
# linear_weight a metre of dx - |dy| on top (34 deg at 9 m: 2.9 m of it; straight: 9 m).
defaults:
  - t1_kick_standing      # everything as stage three, except:
  - override /reward: kick_gated_linear
  - _self_
behaviour:
  init_file: experiments/league/t1_kick_standing/best.xml  # stage three's best candidate (its gains recorded)
reward:
  linear_weight: 0.2      # fitness per metre of dx - |dy|: straightening the 34 deg kick pays about 1.2
optimiser:
  sigma0: 0.05            # in the +-45 deg box: about 4.5 deg; a standing kick's neighbours at stage three's 13 deg all fell (49 generations, best -0.08 against its own 1.67)
  max_generations: 300    # continued across sittings with resume=
  workers: 1              # one core: the other is the T1 get-up's
