# Targeted kick, dissertation eq. 7.2: distance from the final ball to the target, minimised (fitness = -distance).
defaults:
  - /schema/reward/kick@_here_
name: target_distance   # the reward function
