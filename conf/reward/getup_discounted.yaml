# Get-up fitness, dissertation eq. 5.7 (nao_lab/rewards/getup.py).
defaults:
  - /schema/reward/getup@_here_
name: getup_discounted   # the reward function
gamma: 0.98            # eq. 5.7's discount (used by getup_discounted only)
upright_weight: 0.0      # a policy's episodes (optimiser=ppo): weight of the per-step upright term (ours; 0 = off)
joint_speed_weight: 0.0  # a policy's episodes: weight of the per-step joint-speed cost, (rad/s)^2 (ours; 0 = off)
