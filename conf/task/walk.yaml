# The walk (ours; the dissertation's kick began with one): from standing, walk to a target.
defaults:
  - /schema/task/walk@_here_
name: walk              # the task
distance: 5.0           # m from the start torso to the target
direction: 0.0          # deg, the target's bearing from the start heading (left +)
direction_noise: 0.0    # deg, std of the bearing drawn per trial (0: always direction)
heading: null           # deg from the start heading the robot must arrive facing (null: any; a judged figure either way)
heading_tolerance: 20.0 # deg of the arrival heading's error that still counts as success (with heading)
arrive_radius: 0.2      # m of the torso from the target that counts as arriving
timeout: 20.0           # s: an episode that has not arrived ends here (5 m at 0.25 m/s)
start_pose: standing_bent_knees  # standing_bent_knees (FC Portugal's stance) | standing_zero
fall_height: 0.25       # m, torso centre height below which the robot has fallen (the server's not-standing rule)
fall_penalty: 0.5       # fitness lost when the robot falls (eq. W.1 units: 0.5 m/s)
foul_penalty: 0.5       # fitness lost per self-collision foul
clock_period: 0.5       # s: a policy's observation (optimiser=ppo) carries a clock of this period, a stride's (0 = none)
