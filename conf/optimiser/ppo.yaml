# PPO via TorchRL (nao_lab/optimisers/ppo.py): a policy network acting every cycle, trained on the task's
# environment. Defaults are the dissertation's Table 5.2 where it gives them.
defaults:
  - /schema/optimiser/ppo@_here_
name: ppo               # the optimiser
frames_per_batch: 2048  # frames collected per iteration (Table 5.2: batch 2048), over all workers
total_frames: 1000000   # stop after this many frames
max_wall_time: 0.0      # s; stop after this much wall time (0 = no limit)
epochs: 10              # passes over each batch (Table 5.2)
minibatch: 64           # frames per gradient step (Table 5.2)
lr: 0.0001              # Adam's learning rate (Table 5.2: 1e-4)
clip: 0.1               # PPO's clip range epsilon (Table 5.2)
entropy: 0.0            # entropy bonus coefficient (Table 5.2: 0)
gamma: 0.99             # discount (Table 5.2)
lmbda: 0.95             # GAE's lambda (Table 5.2)
critic_coeff: 0.5       # weight of the value loss (Baselines' vf_coef)
max_grad_norm: 0.5      # gradients clipped to this norm (0 = off; Baselines' default)
normalize_advantage: true  # advantages standardised per minibatch (Baselines does)
compile: true           # the update's loss compiled (torch.compile): the same numbers, ~30% less update time; first minibatch ~20 s (eager where no C++ compiler)
hidden: [64, 64]        # hidden layer widths of the policy and the value networks (Baselines' MLP)
activation: tanh        # tanh | relu | elu
distribution: tanh_normal  # tanh_normal (squashed into [-1, 1]) | clipped_normal (a Normal, clipped by the environment)
init_log_std: -0.5      # initial log standard deviation of the actions (state independent, learned)
obs_clip: 10.0          # normalised observations are clipped to +-this
action_mode: absolute   # absolute: the action spans each joint's range (0 = its middle) | delta: it moves last cycle's target (0 = hold) | residual: it moves the teachers' get-up target of this cycle (0 = play the teacher)
delta_max: 10.0         # deg at action +-1: per cycle (delta; the league's speed limit moves a joint 7.0 deg a cycle), or from the teacher's target (residual)
observe_action: false   # the previous action joins the observation
noisy_training: false   # train in the evaluation's noisy world (evaluate.*: beam, joint and command noise): domain randomisation
workers: 1              # collector processes, one environment each (MultiSyncCollector); 1 = in this process; 0 = all cores
envs_per_worker: 8      # worlds stepped in turn by each worker, one batched TorchRL env (its per-step cost shared); batch = workers x envs x steps
seed: 0                 # torch's seed and the environments' episode seeds
eval_every: 10          # iterations between deterministic evaluations
eval_episodes: 10       # episodes per evaluation, seeds 0.. of the training world
checkpoint_every: 10    # iterations between checkpoints (also at the end and on Ctrl-C / SIGTERM)
logger: csv             # TorchRL's logger beside progress.csv: csv | tensorboard | none
summary_trials: 200     # fresh noisy trials of the final policy, with evaluate's noise, for summary.json
init_policy: null       # a policy.pt / checkpoint.pt of an earlier run (same networks) to start from: a curriculum's next stage
# Behaviour cloning before PPO (nao_lab/optimisers/imitation.py): the policy first imitates slot get-ups
teachers: []            # slot get-up XMLs (one per side; each file's task.fall says which); [] = start from random weights; with action_mode=residual also the references (carried in the policy file)
teacher_episodes: 32    # demonstration episodes per teacher, in the training world
teacher_noise: 0.0      # std of noise added to a teacher's executed action (action units, [-1, 1]; the label stays clean): 0.02 already fells most get-ups
imitation_epochs: 100   # passes over the demonstrations
imitation_minibatch: 256  # demonstrations per gradient step
imitation_lr: 0.001     # Adam's learning rate for cloning
imitation_rounds: 0     # DAgger rounds: the clone plays, the teacher labels the states it reaches, the clone is refitted
