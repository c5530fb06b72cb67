# Get-up fitness, dissertation eq. 5.5 (nao_lab/rewards/getup.py).
defaults:
  - /schema/reward/getup@_here_
name: getup_time   # the reward function
