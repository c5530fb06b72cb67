# Walk fitness, eq. W.1 (ours, nao_lab/rewards/walk.py): the speed toward the target, p / T.
defaults:
  - /schema/reward/walk@_here_
name: walk_speed        # the reward function: walk_speed (W.1, once an episode) | walk_progress (W.2, each cycle's gain)
deviation_weight: 0.0   # eq. W.3: fitness lost per m of mean deviation from the start-target line (0 = off)
effort_weight: 0.0      # eq. W.4: fitness lost per (rad/s)^2 of mean squared joint speed (0 = off)
alive_bonus: 0.0        # a policy's episodes (optimiser=ppo): paid each cycle the robot is up (0 = off)
