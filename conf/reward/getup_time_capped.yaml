# Get-up fitness, dissertation eq. 5.6 (nao_lab/rewards/getup.py).
defaults:
  - /schema/reward/getup@_here_
name: getup_time_capped   # the reward function
