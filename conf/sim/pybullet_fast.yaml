# pybullet, the fast preset: the fastest settings that stay physically sound (make bench).
# sim.cycle, the league's agent cycle, is a fact of the league (nao_lab/robot/facts.py CYCLE), not a preset's.
defaults:
  - /schema/sim/pybullet@_here_
engine: pybullet        # the physics engine (nao_lab/sim/engines.py): pybullet
time_step: 0.01         # s per physics substep (2 per cycle): half the cost of the faithful preset
solver_iterations: 30   # Bullet's iterative solver iterations per substep (fewer: faster, more penetration; make bench sweeps it)
lateral_friction: 5.0   # Coulomb mu of robot and ball on the ground, as the faithful preset
spinning_friction: 0.0  # torsional friction
rolling_friction: 0.0   # rolling resistance
contact_stiffness: 0.0  # N/m of soft contacts; 0 = rigid contacts with contact_erp
contact_damping: 0.0    # N*s/m of soft contacts
contact_erp: 0.2        # share of a contact's penetration corrected per substep
drag: lumped            # the server's drag summed onto the torso: 2 engine calls a cycle instead of 46
grip: 0.0               # slip-law emulation off
grip_cap: 1.0           # unused while grip is 0
hold_gain: 0.1          # creep-free motors: share of the position error (vs the commanded speeds' integral) corrected per substep; 0 = plain velocity motors that creep under load
hold_window: 0.035      # rad the motor's reference may lead a stalled joint (bounds the push against the ground)
ball_rolling_friction: 0.0  # rolling resistance of the ball; the server's soft ball contact (CFM 0.05) slows a rolling ball
ball_robot_bounce: 0.0      # restitution of ball on robot, as the faithful preset
