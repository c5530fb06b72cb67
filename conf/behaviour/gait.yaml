# A parametric gait (a walk engine's numbers, nao_lab/behaviours/gait.py): what CMA-ES searches and which file is played.
defaults:
  - /schema/behaviour/gait@_here_
name: gait              # the kind of behaviour
init_file: null         # a gait file (XML, <gait>) to search around; null: the engine's defaults (a slow, safe walk)
searched: []            # the parameters searched (empty: all of nao_lab/behaviours/gait.py PARAMS)
search_radius: 1.0      # share of each parameter's range searched around init_file's value (1: the whole range)
file: null              # the gait file mode=evaluate and mode=replay play
