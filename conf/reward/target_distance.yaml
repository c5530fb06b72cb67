# Targeted kick, dissertation eq. 7.2: distance from the final ball to the target, minimised (fitness = -distance).
defaults:
  - /schema/reward/kick@_here_
name: target_distance   # the reward function
approach_weight: 0.0    # a policy's episodes (optimiser=ppo): per-step weight of the kicking foot's approach to the ball, per m (ours; 0 = off)
progress_weight: 0.0    # a policy's episodes: per-step weight of the ball's progress toward the target (forward: the kick), per m (ours; 0 = off)
