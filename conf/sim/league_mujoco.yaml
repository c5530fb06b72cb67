# The league's 2026 physics in nao-lab's own process tree: rcssservermj's MuJoCo world (its model,
# its MuJoCo 3.5.0, 4 substeps of 5 ms a cycle, its PD law and torque clamps, its sensors' rounding),
# stepped in the league's interpreter without the server's text (nao_lab/sim/league_world.py
# LeanLeague; bit for bit the server's: tests/sim/test_league_conformance.py). What robot=t1|k1 plays on.
defaults:
  - /schema/sim/league@_here_
engine: league    # the physics engine (nao_lab/sim/engines.py): the league's 2026 worlds, for robot=t1|k1
world: lean       # lean (the server's physics, no text: fast) | in_process (rcsssmj's own loop and text) | server (a real rcssservermj)
settle: 1.0       # s a placed robot is held (lying: limp) before its episode starts: the fall comes to rest
# the server's PD law per joint, tau = kp (q* - q) - kd dq within its torque range: the gains every
# target of a behaviour is sent with (a behaviour file records them). At kp 80 the T1's legs sag and it falls.
kp_legs: 200.0    # N m/rad, hips, knees, ankles
kd_legs: 5.0      # N m s/rad
kp_rest: 20.0     # N m/rad, head, arms, waist
kd_rest: 1.0      # N m s/rad
poses: false      # the lean world also reports every body's pose each cycle: what a Rerun recording draws (set by it; a little slower)
