# @package _global_
# The walk with PPO (issue 29), the dissertation's Table 5.2 as it is (conf/optimiser/ppo.yaml: batch
# 2048, 10 epochs, minibatch 64, lr 1e-4, clip 0.1, gamma 0.99, lambda 0.95, no entropy bonus): OpenAI's
# settings for a humanoid learning to walk. The reward is eq. W.2 (each cycle's metres toward the target)
# with a small alive bonus; the episode is task=walk's (5 m, a fall ends it).
defaults:
  - override /sim: mujoco
  - override /task: walk
  - override /reward: walk_progress
  - override /optimiser: ppo
  - _self_
optimiser:
  workers: 1              # one collector process (16 worlds): one core
  envs_per_worker: 16     # worlds stepped in turn by the worker
  total_frames: 5000000   # the dissertation's budget
  max_wall_time: 2400.0   # s: 40 minutes a sitting (resume= continues)
  eval_every: 25          # iterations between deterministic evaluations
  checkpoint_every: 25    # iterations between checkpoints
