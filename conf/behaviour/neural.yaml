# Neural behaviours (a policy network trained by optimiser=ppo): the file mode=evaluate and mode=replay play.
defaults:
  - /schema/behaviour/neural@_here_
name: neural            # the kind of behaviour
checkpoint: null        # a policy.pt, best_policy.pt or checkpoint.pt of an optimiser=ppo run; it carries the world it was trained in
