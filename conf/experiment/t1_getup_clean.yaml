# @package _global_
# The T1's get-up, stage four: stage three's result (experiment=t1_getup_hand, 300 generations from the hand-made
# crab: a pop-up onto the feet in 0.84 s, 100% of 200 lean trials, its generation-221 best 95% of 40 on
# rcssservermj, but its limbs meet up to 133 mm deep: a self-collision the server's referee does not judge and
# nao-lab's 2019 rule fouls at 4 mm) searched again with every mm of self-penetration beyond 2 mm charged.
# From the front: the hand-made roll, a longer hold, then this stage's back get-up (its best, generation 169)
# (experiments/league/t1_getup_front_from_back.py writes it), searched as a whole: task.fall=front
# behaviour.init_file=experiments/league/t1_getup_front_from_back.xml behaviour.slots=13 behaviour.symmetric=false.
defaults:
  - t1_getup_hand         # everything as stage three, except:
  - _self_
behaviour:
  init_file: experiments/league/t1_getup_hand_back/result.xml  # stage three's result (its favourite: 100% of 200 lean trials, 0.84 s; its gains recorded)
task:
  near_foul_depth: 0.002  # m of self-penetration beyond the resting overlap left free (half the 2019 rule's 4 mm)
  near_foul_penalty: 0.05 # fitness per mm beyond it: a 37 mm meeting costs 1.75 of the pop-up's 5.5
optimiser:
  sigma0: 0.05            # in the +-45 deg box: about 4.5 deg around a motion whose slots last 0.07 s
  max_generations: 200    # continued across sittings with resume=
