# Slot behaviours (key frames): what is searched, how it is played, and which file to read.
defaults:
  - /schema/behaviour@_here_
name: slots             # the kind of behaviour (neural: a policy network, conf/behaviour/neural.yaml)
slots: 5                # slots searched (1-64); with an init_file at least its count (fewer is refused; more: copies of its last slot appended)
symmetric: true         # search the 10 left joints + delta per slot, mirrored to the right (roll/yaw flip)
profile: sinusoidal     # interpolation: sinusoidal (the dissertation) | linear (FC Portugal's engine)
init_file: null         # XML of an initial solution (either format); null: search the joint ranges
search_radius: 45.0     # deg around init_file's angles (eq. 6.5)
delta_min: 0.06         # s, the shortest slot (a floor against slots that only slam the joints)
delta_max: 1.0          # s, the longest slot
search_all_joints: false  # with init_file: also search the joints a slot does not list (centred on the target they carry)
gains: {}               # {kp_legs: [lower, upper], ...} (command line: +behaviour.gains.kp_legs=[100,400]): PD gains searched with the slots, one set per behaviour (the league's robots: kp_legs, kd_legs, kp_rest, kd_rest; its file records them)
switch: {}              # {distance: [lower, upper], phase: [lower, upper], slow: [lower, upper], pace: [lower, upper]} (task.approach=walk): the walk-in kick's switch to the slots, searched with them (its file records task.switch_*)
file: null              # XML played by mode=evaluate (either format)
