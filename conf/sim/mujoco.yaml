# MuJoCo: the same robot built as MJCF in code, the server's ODE motor and contact laws solved on
# MuJoCo's constraint rows, one 0.02 s step a cycle as the server (nao_lab/sim/mujoco_backend.py).
# The fast and faithful engine: README, "Engines".
# sim.cycle, the league's agent cycle, is a fact of the league (nao_lab/robot/facts.py CYCLE), not a preset's.
defaults:
  - /schema/sim/mujoco@_here_
engine: mujoco          # the physics engine (nao_lab/sim/engines.py)
solver_iterations: 50   # the constraint solver's iterations per step
friction: 7.0           # Coulomb mu with contacts=soft, standing in for the server's slip law (contacts=ode: the server's own)
drag: bodies            # the server's drag: bodies (each body) | lumped (on the torso) | off
contacts: ode           # the contact law: ode (the server's equations on MuJoCo's rows) | soft (MuJoCo's own, Coulomb friction)
# the ball-robot contact (contacts=ode), fitted to the server's shots at the foot (r0_ball_contact:
# rebounds at 2, 4, 8 m/s within 3%; experiments/kick/fit_contact.py -> contact_fit.json). The
# server's own mix (0.55 / 0.025 / 0.30 / 0.8) rebounds 36% slow at 2 m/s and 21% fast at 4 m/s here.
ball_robot_erp: 0.0678     # share of the ball's penetration into the robot corrected per step
ball_robot_cfm: 0.00459    # softness of the ball-robot normal row (constraint force mixing)
ball_robot_slip: 0.0282    # force-dependent slip of the ball-robot friction rows
ball_robot_bounce: 0.846   # ball-robot restitution above the ball's minimum bounce speed (0.8 m/s)
# the robot-ground contact (contacts=ode): the server's mix of the robot's and the field's surfaces
# (ERP (0.6 + 0.2) / 2, the robot's CFM and slip). Not fitted: the long kick's outcome swings 0-4.6 m
# over settings near these without a trend (experiments/kick/long_kick_replay.py --scan).
ground_robot_erp: 0.4      # share of a body's penetration into the ground corrected per step
ground_robot_cfm: 0.0001   # softness of the robot-ground normal row
ground_robot_slip: 0.005   # force-dependent slip of the robot-ground friction rows, m/(N*s)
