# @package _global_
# Getup on MuJoCo, stage two: CMA-ES around stage one's result with the margins that took the
# pybullet get-up to 99% (experiment=getup_a_margin: a 1 s hold, the time floor, costs for
# near-fouls and sway, 8 trials per candidate under the full evaluation noise).
# behaviour.init_file=<stage one's result.xml> and task.fall as stage one.
defaults:
  - getup_a_margin        # everything as the pybullet third stage, except:
  - override /sim: mujoco
  - _self_
behaviour:
  init_file: ???          # stage one's result.xml (experiments/getup/run_mujoco_<fall>/result.xml)
optimiser:
  max_generations: 150    # about 15 minutes on 2 cores
  max_wall_time: 0.0      # no wall-time limit: the budget is the generations
