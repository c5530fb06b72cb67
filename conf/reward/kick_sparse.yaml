# Kick fitness, dissertation eq. 6.4: (dx^2 - dy^2)/256 at the episode's end (neural behaviours).
defaults:
  - /schema/reward/kick@_here_
name: kick_sparse   # the reward function
