# Get-up fitness, dissertation eq. 5.5 (nao_lab/rewards/getup.py).
defaults:
  - /schema/reward@_here_
name: getup_time   # the reward function
gamma: 0.98            # eq. 5.7's discount (used by getup_discounted only)
