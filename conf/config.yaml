# nao-lab's root config. Every group below has one file per choice in conf/<group>/;
# any key can be overridden on the command line (nao-lab sim.time_step=0.01 robot=nao2).
defaults:
  - nao_lab_schema        # typed schema (nao_lab/config.py): typos, wrong types and unknown choices fail at compose time
  - sim: pybullet         # physics: pybullet (faithful, default) | pybullet_fast (sound and fast) | mujoco (fast, closest to the server; ball contact fitted) | league_mujoco, league (the 2026 robots' in-process world, the real rcssservermj); before robot, whose file may choose it
  - robot: nao0           # NAO type: nao0 (standard) .. nao4 (toes), the old league's heterogeneous types; t1, k1: the 2026 league's Booster robots (their own engine: sim=league_mujoco, chosen by their file)
  - server: league        # the league server around the physics: command delay, beam and sensor noise
  - noise@evaluate: evaluation  # the evaluation's noise (conf/noise/evaluation.yaml): evaluate.beam_noise_xy, beam_noise_angle, noise_joint, noise_command
  - referee: penetration  # self-collision rule: penetration (2019 rule, 4 mm) | simspark (the server's own test)
  - task: getup           # the skill: getup | kick | targeted_kick | walk
  - optional reward: ${task}  # fitness: the task's own (conf/reward/<task>.yaml) | getup_final_height (5.4) | getup_time (5.5) | getup_time_capped (5.6) | getup_discounted (5.7) | kick_distance (6.2) | kick_slot_gated (6.3) | kick_gated_linear (6.3 + a metre's worth, ours) | kick_sparse (6.4) | target_distance (7.2) | walk_speed (W.1, ours) | walk_progress (W.2, ours)
  - behaviour: slots      # slot behaviours: slots searched, symmetry, profile, initial solution, file to evaluate | gait: a parametric walk (task=walk) | neural: a policy file
  - optimiser: cma        # the optimiser: cma (CMA-ES via pycma)
  - recorder: none        # watching: none | rerun (episodes, series and fitness curves in Rerun)
  - optional task_optimiser: ${task}_${optimiser}_${behaviour}  # the trio's own tweaks, if it has a file (getup_cma_slots: refine the committed get-up)
  - optional robot_task: ${robot}_${task}  # the robot and task's own, if they have a file (t1_getup: the T1's stand)
  - optional robot_search: ${robot}_${task}_${optimiser}_${behaviour}  # the robot's own search, if it has a file (t1_getup_cma_slots: no NAO init)
  - _self_
  - experiment: null      # a whole setup as one diff: getup_a | getup_a_robust | getup_b | fcp_getup | kick_cma | kick_mujoco (conf/experiment/)
  - override hydra/launcher: joblib  # -m grids run in parallel here; jobs x workers never exceed the cores (workers=0: a share each)

mode: run                 # run: optimise (task + optimiser) | evaluate: play behaviour.file | replay: play it and record it | summarise: a multirun's table | check: robot summary + passive episode | demo: wave the arms
seed: 0                   # seeds the demo and check episodes (optimisations use optimiser.seed)
resume: null              # a run directory: continue its checkpoint (mode=run)
# modules: [<module>, ...]  further modules to import first: a task of another package registers itself; its task file sets them (tests/conf/task/squat.yaml)

evaluate:                 # mode=evaluate, and the fresh trials of a run's summary
  trials: 200             # episodes played
  seed: 7                 # first seed of the trials
  workers: 0              # worker processes; 0 = all cores
  target_grid: [4, 3]     # targeted kick: targets at the cells of an nx x ny grid over task.target_box, each played trials/(nx*ny) times

replay:                   # mode=replay: play behaviour.file and record it (recorder=rerun; chosen if recorder=none)
  episodes: 1             # episodes recorded, seeds from evaluate.seed
  noise: false            # false: noiseless, the behaviour as designed | true: evaluate's noise, as its trials

summarise:                # mode=summarise: a multirun directory's jobs as summary.md, summary.csv and grid_fitness.png in it
  dir: null               # the multirun directory (multirun/<date>/<time>, or its hydra.sweep.dir)
  seed_keys: [optimiser.seed, evaluate.seed]  # swept keys averaged over (mean +- sd); every other swept key makes a setting

env:                      # mode=check and mode=demo
  start_pose: standing_bent_knees  # standing_zero | standing_bent_knees | lying_face_up | lying_face_down | fall_back | fall_forward
  ball: false             # put the ball (r 0.042 m, 0.026 kg) in the world

demo:                     # mode=demo: wave the arms on sine targets while standing
  seconds: 3.0            # episode length, s of simulated time
  amplitude_deg: 40.0     # sine amplitude on the shoulder pitch and roll joints
  frequency_hz: 0.5       # sine frequency

hydra:                    # the joblib launcher's hydra.launcher.n_jobs (default -1: one job per core) sets how many grid jobs run at once
  job:
    name: nao-lab         # names the run's log file
  callbacks:
    summarise:            # a -m grid's summary.md, summary.csv and grid_fitness.png, written into its sweep dir when its last job ends
      _target_: nao_lab.summarise.SummariseAtEnd  # ~hydra.callbacks.summarise: summarise by hand only
  help:
    app_name: nao-lab     # shown by nao-lab --help
    header: "nao-lab: optimise low-level skills of the RoboCup 3D league's simulated NAO (pybullet, Hydra)"  # first line of --help
    footer: "Examples: nao-lab mode=check robot=nao2 | nao-lab sim=pybullet_fast | nao-lab --cfg job"  # last line of --help

check:                    # mode=check
  cycles: 100             # passive episode length (cycles of 20 ms): motors hold speed 0
