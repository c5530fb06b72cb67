# MuJoCo: the same robot built as MJCF in code, the server's ODE motor and contact laws solved on
# MuJoCo's constraint rows, one 0.02 s step a cycle as the server (nao_lab/sim/mujoco_backend.py).
# The fast and faithful engine: README, "Engines".
defaults:
  - /schema/sim/mujoco@_here_
engine: mujoco          # the physics engine (nao_lab/sim/engines.py)
cycle: 0.02             # s, the league's agent cycle (50 Hz)
time_step: 0.02         # s per physics step: one a cycle, as the server (one dWorldStep of 0.02 s); must divide the cycle
solver_iterations: 50   # the constraint solver's iterations per step
friction: 7.0           # Coulomb mu with contacts=soft, standing in for the server's slip law (contacts=ode: the server's own)
drag: bodies            # the server's drag: bodies (each body) | lumped (on the torso) | off
contacts: ode           # the contact law: ode (the server's equations on MuJoCo's rows) | soft (MuJoCo's own, Coulomb friction)
