# @package _global_
# The T1's kick, stage five: stage four's best (experiment=t1_kick_straight, 165 generations: 16.5 m, +5.5 deg,
# falls 2% over 40 lean trials) searched again facing its kick. Stage four straightened the ball by turning the
# robot (its generation-143 best spun 98 deg left on its standing foot within 0.5 s of the kick, and on
# rcssservermj its vision lost the ball in 40 of 40 trials; the committed best turns 76-79 deg, 26 of 40 lost);
# here every radian of the torso's largest turn costs.
defaults:
  - t1_kick_straight      # everything as stage four, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_kick_straight/best.xml  # stage four's best (its gains recorded)
task:
  turn_penalty: 1.0       # per radian of the torso's largest turn from its start heading: the 98 deg spin costs 1.7
                          # (at 3.0 every neighbour of the spinning kick scored below zero for 18 generations)
optimiser:
  max_generations: 40     # a short stage: at 1.0 a radian a first run kept a 61 deg turn for an 18 m kick by generation 17
