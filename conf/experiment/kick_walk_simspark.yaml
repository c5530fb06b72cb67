# @package _global_
# The walk-in kick's stage on the league's own server (issue 29, item 5): CMA-ES around the committed
# walk-in kick (stage 2, made on MuJoCo: 5.37 m there over 25 places, no fall), every candidate played on
# rcssserver3d (sim=simspark, one server per worker), as the get-ups' server stage (experiment=getup_simspark).
# The server reports no contacts, so eq. 6.3's gate cannot be read there: eq. 6.2 (dx^2 - dy^2, the
# dissertation's first kick fitness) with a fall that costs as much as the step from 5 to 6 m. The server
# sends the ball off the foot at 1.76x its speed (MuJoCo's fitted contact: 1.15-1.38x), so the swing that
# MuJoCo found can be tuned where it hits hardest. Trials as the judgement's: varied ball places, the start's
# beam noise, no added joint or command noise (the server's own). Needs `make simspark`.
defaults:
  - kick_walk_mujoco_linear  # everything as stage 2 (walk-in, 3 slots, the switch searched), except:
  - override /sim: simspark
  - override /reward: kick_distance
  - _self_
behaviour:
  init_file: experiments/kick/run_walk_mujoco_linear/result.xml  # the committed walk-in kick (stage 2, 155 min)
server:
  noise_joint: 0.0        # deg: the judgement's (no added sensor noise on the server)
  noise_command: 0.0      # rad/s: likewise
evaluate:
  trials: 25              # the summary's: the judgement's 25 ball places
  workers: 1              # a server's trials one after another, as judged
  noise_joint: 0.0        # as the search's
  noise_command: 0.0      # rad/s: likewise
task:
  fall_penalty: 11.0      # eq. 6.2's step from 5 m to 6 m (36 - 25): a fall is never worth a metre
  foul_penalty: 11.0      # a foul likewise (eq. 6.3 units were 1.0)
optimiser:
  sigma0: 0.02            # in the unit box (about 2 deg): stage 2 ended at 0.021; 0.1 (9 deg) missed the ball in all 16
  trials: 4               # ball places per candidate (a server trial is about 2.5 s of a core)
  workers: 2              # one server each
  summary_trials: 25      # the judgement's 25 places
  max_wall_time: 6000.0   # s: 100 minutes (a generation of 64 server trials: about 68 s on 2 cores)
