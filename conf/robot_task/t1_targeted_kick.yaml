# @package _global_
# What robot=t1 task=targeted_kick adds to the task: the T1's kick on the league's 2026 world (the lean world's ball).
task:
  robot_position: [-3.0, 0.0]  # m: where the league's monitor places the robot (nao_lab.sim.league_play.FIELD_SPOT)
  field_size: [55.0, 36.0]     # m: the league's field (rcsssmj's FIFA 7 vs 7 field, its default rule book)
  ball_offset: [0.24, 0.0]     # m from the kicking foot's box centre: the ball (r 0.11 m) 2 cm ahead of the toe
  fall_height: 0.39            # m of torso height: halfway between lying and the ready stance (nao-lab mode=check robot=t1)
  rollout_distance: 0.0         # never rolled out: the robot shares the ball's world and may fall while it rolls, so every cycle is stepped and watched
  rollout_distance: 0.0         # never rolled out: the robot shares the ball's world and may fall while it rolls, so every cycle is stepped and watched
