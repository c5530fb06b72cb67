# Kick fitness, dissertation eq. 6.4: (dx^2 - dy^2)/256 at the episode's end (neural behaviours).
defaults:
  - /schema/reward/kick@_here_
name: kick_sparse   # the reward function
approach_weight: 0.0    # a policy's episodes (optimiser=ppo): per-step weight of the kicking foot's approach to the ball, per m (ours; 0 = off)
progress_weight: 0.0    # a policy's episodes: per-step weight of the ball's progress toward the target (forward: the kick), per m (ours; 0 = off)
