# Get-up fitness, dissertation eq. 5.7 (nao_lab/rewards/getup.py).
defaults:
  - /schema/reward/getup@_here_
name: getup_discounted   # the reward function
gamma: 0.98            # eq. 5.7's discount (used by getup_discounted only)
