# Get-up fitness, dissertation eq. 5.4 (nao_lab/rewards/getup.py).
defaults:
  - /schema/reward/getup@_here_
name: getup_final_height   # the reward function
