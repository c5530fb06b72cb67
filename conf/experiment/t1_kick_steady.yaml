# @package _global_
# The T1's kick, stage six: stage five's result (experiment=t1_kick_facing, 100 generations: 14.5 m, +2.7 deg,
# turn 38 deg over 200 lean trials, but falling in 8% of them and in 2 of 200 on rcssservermj) searched again
# for a kick that never falls. At stage two's 5.0 a fall in 8% of trials costs 0.4, two metres of ball; here a
# fall costs more than any kick on the field pays, and each candidate is judged over twice as many trials, so
# one that falls once in a dozen is seen to fall.
defaults:
  - t1_kick_facing        # everything as stage five, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_kick_facing/result.xml  # stage five's result (its gains recorded)
task:
  fall_penalty: 20.0      # fitness lost per fall: a 15 m kick scores about 3, so one fall in 8 trials costs 2.5
optimiser:
  sigma0: 0.03            # in the +-45 deg box: about 2.7 deg: a neighbourhood of a kick that already stands in 92%
  trials: 8               # noisy trials per candidate: a fall rate of 8% shows in 49% of candidates (stage five's 4 trials: 28%)
  max_generations: 60     # continued across sittings with resume=
  workers: 2              # both cores
