# Self-collision rule as the 2019 rules state it: penetration deeper than 4 mm is a foul.
defaults:
  - /schema/referee@_here_
mode: penetration     # true penetration depth of the server's collider boxes, pair by pair
tolerance: 0.004      # m beyond a pair's resting overlap (the 2019 rules' 4 mm)
penalty: freeze       # freeze (as the server) | record (count fouls only) | off (no checks)
frozen_time: 1.0      # s the involved limbs' joints are held at speed 0
thaw_time: 2.0        # s after unfreezing during which they cannot be frozen again
allowance_poses:      # poses whose overlaps are not fouls (thigh and forearm overlap ~17 mm with the arms down)
  - zero
  - fcp_zero
