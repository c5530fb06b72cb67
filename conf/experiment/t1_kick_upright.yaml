# @package _global_
# The T1's kick, stage two: stage one's best (experiment=t1_kick, 88 generations: 21.2 m, 20 deg left, every
# trial falling) searched again for a kick that stands. Eq. 6.3 grows with the distance squared, so stage
# one's fall penalty (0.5) was bought back by 9 m of ball; here a fall costs more than any kick on the field pays.
defaults:
  - t1_kick               # everything as stage one, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_kick/best.xml  # stage one's best candidate (its gains recorded)
task:
  fall_penalty: 5.0       # eq. 6.3 units: a 30 m kick pays 4.5, so no fall is worth it
  sway_penalty: 0.3       # per radian of the torso's largest tilt: a signal in every trial, not only the ones that fall
