# @package _global_
# Walk on MuJoCo (issue 29): CMA-ES over the parametric gait (behaviour=gait), 5 m to a target whose
# bearing is drawn per trial (so the steering is searched too), under the evaluation's noise, the
# world's (masses, motors, grip, softness, delay: conf/noise/world.yaml): with four times the command
# noise on the command line (server.noise_command=0.2), what made the get-ups searched on MuJoCo carry
# over to the league's server (issue 28; experiments/walk/README.md has the commands run).
defaults:
  - /noise@server: world  # the world's noise on the evaluation's (conf/noise/world.yaml)
  - override /sim: mujoco
  - override /task: walk
  - override /behaviour: gait
  - _self_
behaviour:
  init_file: experiments/walk/hand_gait.xml  # by hand: 12 cm steps, 0.35 s strides (0.51 m/s on MuJoCo without noise)
  search_radius: 0.3      # a third of each parameter's range around it
task:
  direction_noise: 5.0    # deg: the target a little off the start heading in most trials
optimiser:
  popsize: 16             # candidates per generation
  trials: 4               # noisy trials per candidate, averaged
  max_generations: 250    # about 25 minutes on 2 cores
  max_wall_time: 0.0      # no wall-time limit: the budget is the generations
