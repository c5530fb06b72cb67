# nao-lab's root config. Every group below has one file per choice in conf/<group>/;
# any key can be overridden on the command line (nao-lab sim.time_step=0.01 robot=nao2).
defaults:
  - nao_lab_schema        # typed schema (nao_lab/config.py): typos and wrong types fail at compose time
  - robot: nao0           # NAO type: nao0 (standard) .. nao4 (toes); the league's heterogeneous types
  - sim: pybullet         # physics: pybullet (faithful, default) | pybullet_fast (sound and fast)
  - server: league        # the league server around the physics: command delay, beam and sensor noise
  - referee: penetration  # self-collision rule: penetration (2019 rule, 4 mm) | simspark (the server's own test)
  - _self_

mode: run                 # run: the main job (for now a short demo episode) | check: robot summary and a passive episode
seed: 0                   # seeds every random stream of a run (beam noise, sensor noise)

env:
  start_pose: standing_bent_knees  # standing_zero | standing_bent_knees | lying_face_up | lying_face_down | fall_back | fall_forward
  action_mode: targets    # targets (20 joint angles, deg) | targets_all (22) | speeds (raw rad/s)
  ball: false             # put the ball (r 0.042 m, 0.026 kg) in the world

demo:                     # mode=run for now: wave the arms on sine targets while standing
  seconds: 3.0            # episode length, s of simulated time
  amplitude_deg: 40.0     # sine amplitude on the shoulder pitch and roll joints
  frequency_hz: 0.5       # sine frequency

hydra:
  job:
    name: nao-lab         # names the run's log file
  help:
    app_name: nao-lab     # shown by nao-lab --help
    header: "nao-lab: optimise low-level skills of the RoboCup 3D league's simulated NAO (pybullet, Hydra)"  # first line of --help
    footer: "Examples: nao-lab mode=check robot=nao2 | nao-lab sim=pybullet_fast | nao-lab --cfg job"  # last line of --help

check:                    # mode=check
  cycles: 100             # passive episode length (cycles of 20 ms): motors hold speed 0
