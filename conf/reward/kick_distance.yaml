# Kick fitness, dissertation eq. 6.2: dx^2 - dy^2 (nao_lab/rewards/kick.py).
defaults:
  - /schema/reward/kick@_here_
name: kick_distance   # the reward function
