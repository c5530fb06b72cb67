# The kick (dissertation chapter 6): standing behind the ball, play the behaviour, the ball rolls.
defaults:
  - /schema/task/kick@_here_
name: kick              # the task
robot_position: [-12.0, 0.0]  # m, field coordinates of the robot's torso, facing +x (room for a 27 m kick)
field_size: [30.0, 20.0]      # m, the league field, centred on its origin
kicking_foot: rfoot     # the ball lies in front of this foot (FC Portugal's kicks use the right)
touch_by: feet          # whose first touch of the ball is a kick: feet (either) | kicking_foot (a ball first met by the other foot scores s_b = 0)
ball_offset: [0.168, -0.053]  # m, ball centre from the foot centre, robot frame: type 0's FC Portugal ball window
ball_noise: 0.0         # m, std per axis of the ball offset (the walk's imprecision; nao-lab places the robot)
stance: bent_knees      # pose held before and after the behaviour: bent_knees (Zero_Bent_Knees) | zero
after_move: direct      # how the joints return to the stance after the behaviour: direct (each at top speed: kick_cma's kick
                        # meets the ball in that return) | harmonised (each limb's joints arriving together, as task=getup)
settle_time: 0.5        # s holding the stance with the ball in place before the behaviour
timeout: 15.0           # s after the behaviour starts (a 20 m kick rolls for about 7 s)
stop_speed: 0.01        # m/s: the ball counts as stopped below this
fall_height: 0.25       # m, torso centre height below which the robot has fallen (the server's not-standing rule)
fall_watch: 1.0         # s after the behaviour during which the robot is watched for a fall
rollout_distance: 1.0   # m: a ball this far from the torso, touching nothing, rolls on alone (same physics, no robot cost; 0 = never)
touch_time: 3.0         # s: a policy's episode (optimiser=ppo) whose ball is still untouched this long ends
target_box: [0.0, 15.0, 0.0, 10.0]  # m, [x_min, x_max, y_min, y_max] of targets (targeted kick only: conf/task/targeted_kick.yaml)
target: null            # m, [x, y] fixed target (targeted kick only; null: drawn in target_box)
foul_penalty: 1.0       # fitness lost per self-collision foul
fall_penalty: 0.5       # fitness lost when the robot falls (eq. 6.3 units: 0.5 = 128 m^2, 18 -> 14 m)
near_foul_depth: 0.0    # m of self-penetration beyond a pair's resting overlap still free of near_foul_penalty (the rule fouls at 0.004)
near_foul_penalty: 0.0  # fitness lost per mm beyond near_foul_depth: keeps a margin to the foul (0 = off)
sway_penalty: 0.0       # fitness lost per radian of the torso's largest tilt during the kick and the fall watch (0 = off)
turn_penalty: 0.0       # fitness lost per radian of the torso's largest turn from its start heading (0 = off; a robot turned away loses its ball from view)
# the walk-in kick (the dissertation's setup: "the agent walks to the ball ..., then tries to shoot the ball")
approach: stand         # stand: the robot stands behind the ball | walk: it walks to the ball with approach_gait, then the slots take over
approach_gait: experiments/walk/best_gait.xml  # the gait it walks with (approach=walk): the committed walk
approach_distance: [1.0, 2.0]  # m, [min, max] of the ball's gap ahead of its kick place at the start (approach=walk), drawn per trial
approach_timeout: 10.0  # s the walk may take; then the slots start wherever the robot is
switch_distance: 0.1    # m of the ball's gap at which the slots take over (a behaviour that searched it records its own)
switch_phase: 0.0       # share of the gait's stride (0: the left foot lifts) at which they take over
switch_slow: 0.0        # m before the switch over which the walk's steps shrink (0 = full pace into the kick)
switch_pace: 0.2        # the share of the gait's step left at the switch, where switch_slow > 0 (0: stepping in place)
