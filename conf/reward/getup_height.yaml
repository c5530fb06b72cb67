# Get-up reward for a policy (optimiser=ppo), dissertation eq. 5.8: min(0.54, h_t)/0.54 every cycle (the dissertation's policy learned to sit with it).
defaults:
  - /schema/reward/getup@_here_
name: getup_height     # the reward function
upright_weight: 0.0      # weight of the per-step upright term, the torso axis' cosine to vertical (ours; 0 = off)
joint_speed_weight: 0.0  # weight of the per-step joint-speed cost, mean squared (rad/s)^2 (ours; 0 = off)
stand_to_timeout: false  # the stable stand that ends the episode also pays standing's per-step reward for the cycles left to the timeout (ours; false = the dissertation's)
