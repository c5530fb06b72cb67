# Kick fitness, ours beside eq. 6.3: eq. 6.3 plus linear_weight per metre of dx - |dy| once the
# swing gate is passed. Eq. 6.3 pays 0.023 a metre at 3 m against a fall's 0.5, so its searches
# bought safety with distance (experiments/kick/README.md); here a metre keeps its worth at short range.
defaults:
  - /schema/reward/kick@_here_
name: kick_gated_linear  # the reward function
linear_weight: 0.1       # fitness per metre of dx - |dy| on top of eq. 6.3 (a fall's 0.5 = 5 m)
