# pybullet, the faithful preset: the settings that best match the league server (make fidelity).
# sim.cycle, the league's agent cycle, is a fact of the league (nao_lab/robot/facts.py CYCLE), not a preset's.
defaults:
  - /schema/sim/pybullet@_here_
engine: pybullet        # the physics engine (nao_lab/sim/engines.py): pybullet
time_step: 0.005        # s per physics substep; must divide the cycle (0.005 x 4: fidelity_notes.md)
solver_iterations: 50   # Bullet's iterative solver; 10 breaks the replays, 200 changes little
lateral_friction: 5.0   # Coulomb mu of robot and ball on the ground; high, as the server's is unlimited (make fidelity: 0.5 -> 5 stands the back get-up; 10 moves the sweep further off)
spinning_friction: 0.0  # torsional friction (the server has none)
rolling_friction: 0.0   # rolling resistance (the server has none)
contact_stiffness: 0.0  # N/m of soft contacts; 0 = pybullet's rigid contacts with contact_erp
contact_damping: 0.0    # N*s/m of soft contacts (used when contact_stiffness > 0)
contact_erp: 0.2        # share of a contact's penetration corrected per substep
drag: bodies            # the server's drag (-0.01 v, -0.01 omega): bodies (each body) | lumped (on the torso) | off
grip: 0.0               # N*s/m per contact point emulating the server's slip law; 0 = off (Coulomb only)
grip_cap: 1.0           # grip limited to grip_cap * link mass / cycle / contacts (explicit-force stability)
hold_gain: 0.1          # creep-free motors: share of the position error (vs the commanded speeds' integral) corrected per substep; 0 = plain velocity motors that creep under load
hold_window: 0.035      # rad the motor's reference may lead a stalled joint (bounds the push against the ground)
ball_rolling_friction: 0.0  # rolling resistance of the ball; the server's soft ball contact (CFM 0.05) slows a rolling ball
ball_robot_bounce: 0.0      # restitution of ball on robot: the fact sheet's 0.8 sends FCP's kicks 1.3-2.6x the server's distance, 0 1.2-2.1x (make fidelity); ball on ground is always 0.8
