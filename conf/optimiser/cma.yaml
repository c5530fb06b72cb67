# CMA-ES via pycma: ask, evaluate in parallel, tell.
defaults:
  - /schema/optimiser/cma@_here_
name: cma               # the optimiser
popsize: 16             # candidates per generation
sigma0: 0.25            # initial step size in the encoding's unit box (1 = a parameter's whole range)
seed: 1                 # pycma's seed; trial seeds derive from it, the generation, the candidate and the trial
max_generations: 30     # stop after this many generations
max_wall_time: 240.0    # s; stop after this much wall time (0 = no limit)
target_fitness: null    # stop once the best mean fitness reaches this (null = never)
trials: 2               # episodes per candidate, averaged (they differ only with server noise on)
workers: 0              # worker processes (evaluator=ray: actors), one world each; 0 = all cores (Ray: all the cluster's CPUs)
checkpoint_every: 5     # generations between checkpoints (also written on Ctrl-C and at the end)
summary_trials: 200     # fresh trials of the best behaviour, with evaluate's noise, for summary.json
evaluator: process      # process: worker processes here | ray: Ray actors, one world each (a local Ray, or ray_address's cluster)
ray_address: null       # evaluator=ray: a running cluster to join (e.g. 10.0.0.5:6379, or auto); null: start a local Ray with this machine's cores
options: {}             # any further pycma option, passed as it is (e.g. {CMA_diagonal: true})
