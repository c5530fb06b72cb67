# Self-collision rule as rcssserver3d 0.7.3 actually judges it (boxcollider.cpp, naosoccersim.rb).
defaults:
  - /schema/referee@_here_
mode: simspark        # 15-axis box test with un-normalised edge axes, replicated exactly
tolerance: 0.04       # m, SelfCollisionsTolerance as the server loads it
penalty: freeze       # freeze (as the server) | record (count fouls only) | off (no checks)
frozen_time: 1.0      # s, SelfCollisionJointFrozenTime (soccerruleaspect.cpp, naosoccersim.rb)
thaw_time: 2.0        # s, SelfCollisionJointThawTime
allowance_poses: []   # unused in this mode
