# Kick fitness, dissertation eq. 6.3: slot-gated, s_b/S until the swing, then 1 + (dx^2 - dy^2)/256.
defaults:
  - /schema/reward/kick@_here_
name: kick_slot_gated   # the reward function
