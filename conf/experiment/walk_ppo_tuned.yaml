# @package _global_
# The walk with PPO, our own settings beside Table 5.2's (experiment=walk_ppo): each action moves last
# cycle's targets (action_mode=delta, at most 3 deg a cycle) so that an untrained policy stands rather
# than thrashes, a narrower start to the actions' noise, a larger learning rate and the previous action
# observed; the same reward and episode.
defaults:
  - walk_ppo              # everything as the Table 5.2 run, except:
  - _self_
optimiser:
  action_mode: delta      # the action moves last cycle's target (0 = hold)
  delta_max: 3.0          # deg a cycle at action +-1
  observe_action: true    # the previous action joins the observation
  init_log_std: -1.0      # the actions' noise starts at 0.37 of their range
  lr: 0.0003              # Adam's learning rate (Table 5.2: 1e-4)
