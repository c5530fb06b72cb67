# @package _global_
# What robot=k1 task=getup optimiser=cma behaviour=slots adds (after conf/task_optimiser's, which refines the
# NAO's committed get-up): the K1's slot search.
behaviour:
  init_file: null         # search from the joint ranges (a NAO's get-up is no K1's: nao-lab refuses to play one on it)
  search_radius: 45.0     # deg around an init_file's angles, if one is given (eq. 6.5)
  delta_max: 1.0          # s per slot
