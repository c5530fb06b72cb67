# Walk fitness, eq. W.2 (ours, nao_lab/rewards/walk.py): the metres gained toward the target, paid each cycle.
defaults:
  - walk_speed          # every key as walk_speed, except:
  - _self_
name: walk_progress     # the reward function
alive_bonus: 0.02       # a policy's episodes: a standing cycle pays what 2 cm of progress does (a fall ends the pay)
