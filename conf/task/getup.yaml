# The get-up (dissertation chapter 5): lying after a fall, play the behaviour, stand up.
defaults:
  - /schema/task/getup@_here_
name: getup             # the task
fall: back              # back | front: which way the robot falls before getting up
start: fall             # fall: a real fall from standing | placed: put down lying | fall_zero: a fall, then FC Portugal's Get_Up state 0 (its Zero pose until calm)
timeout: 10.0           # s after the behaviour starts; the dissertation's 10 s
standing_height: null   # m, head height standing; null: the robot's (a NAO's 0.54, type 0's in the zero pose, robot/facts.py; a T1's or K1's in its ready stance, read as its world starts)
stand_tolerance: 0.02   # m below standing_height that still counts as standing (the zero pose rests 1 mm low)
stand_ceiling: null     # m above standing_height beyond which the head is in the air, not standing (null: no limit; a NAO of type 1 or 3 stands 4-6 cm higher)
stand_hold: 0.5         # s the head must stay up (torso upright) to count as a stable stand
after_pose: zero        # pose held once the behaviour is over: zero | bent_knees (FC Portugal's Zero_Bent_Knees)
after_move: harmonised  # how the joints reach it: harmonised (straight in joint space, each limb's joints arriving together,
                        # as a key frame) | direct (each at its top speed: a fallen robot's feet cut through each other)
                        # | fcp (FC Portugal's poses: all joints paced to arrive together, re-planned each cycle)
still_time: 1.0         # s: a robot lying still this long after the behaviour ends the episode early
foul_penalty: 0.5       # fitness lost per self-collision foul (so the optimum is collision-free)
airborne_penalty: 2.0   # fitness lost per second with no body part on the ground (hops that exploit the contacts)
time_floor: 0.0         # s: rewards see max(dt, time_floor), so faster stands earn no more (0 = off: the dissertation's equations)
near_foul_depth: 0.0     # m of self-penetration beyond a pair's resting overlap still free of near_foul_penalty (the rule fouls at 0.004)
near_foul_penalty: 0.0   # fitness lost per mm beyond near_foul_depth: keeps a margin to the foul (0 = off)
sway_penalty: 0.0        # fitness lost per radian of the torso's largest tilt while held standing: prefers stands that settle (0 = off)
observe_time: false      # a policy's observation (optimiser=ppo): the time since the episode began (s) joins it; slot behaviours ignore it
extra_starts: []         # a policy's other start poses beside the fall, each episode drawing one: crouching | half_crouching | sitting (slot behaviours refuse them)
extra_share: 0.5         # the share of a policy's episodes that start from one of extra_starts
