# @package hydra.launcher
# nao-lab's grid jobs on a Slurm cluster, through submitit (hydra-submitit-launcher): one job per allocation.
# `nao-lab -m hydra/launcher=slurm ...`; the plugin's own hydra/launcher=submitit_slurm takes every key below too.
defaults:
  - submitit_slurm
cpus_per_task: 8          # cores a job gets: optimiser.workers=0 uses all of them (the allocation, not the node)
mem_gb: 8                 # memory a job gets (a world is about 250 MB)
timeout_min: 150          # minutes before Slurm stops a job: above optimiser.max_wall_time plus the summary; resume= goes on
nodes: 1                  # one node per job (its evaluator's workers are processes there)
tasks_per_node: 1         # one nao-lab process per job
partition: null           # the Slurm partition (null: the cluster's default)
submitit_folder: ${hydra.sweep.dir}/.submitit/%j  # submitit's own logs, beside the jobs' directories
