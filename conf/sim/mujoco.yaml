# MuJoCo: the same robot built as MJCF in code, ODE's motor law (nao_lab/sim/mujoco_backend.py).
# Not yet calibrated against the server's traces (issue 12): use it to compare, not for results.
defaults:
  - /schema/sim/mujoco@_here_
engine: mujoco          # the physics engine (nao_lab/sim/engines.py)
cycle: 0.02             # s, the league's agent cycle (50 Hz)
time_step: 0.02         # s per physics step: one a cycle, as the server (one dWorldStep of 0.02 s); must divide the cycle
solver_iterations: 50   # the constraint solver's iterations per step
friction: 7.0           # Coulomb mu of robot and ball on the ground: high, standing in for the server's slip law (fidelity_notes.md)
drag: bodies            # the server's drag: bodies (each body) | lumped (on the torso) | off
contacts: ode           # the contact law: ode (the server's equations on MuJoCo's rows) | soft (MuJoCo's own, Coulomb friction)
