#!/usr/bin/env bash
# Every committed NAO skill judged on the league's own server, rcssserver3d (sim=simspark; `make simspark`
# builds it): each file over 200 noisy trials (the evaluation's noise: starts moved 1 cm and turned 2 deg,
# joint sensors 0.2 deg, commands 0.05 rad/s) and over 16 varied starts without the sensor and command noise
# (what ../shared/simspark/robust.py varies). Results: experiments/simspark/<name>/{noisy_200,starts_16}/
# evaluation.json; the table in experiments/simspark/README.md. FC Portugal's: SIM=simspark
# experiments/getup/evaluate_fcp.sh and experiments/kick/evaluate_fcp.py ... sim=simspark.
# `bash experiments/simspark/judge.sh <name> ...` judges only those.
set -euo pipefail
cd "$(dirname "$0")/../.."
NAO_LAB=.venv/bin/nao-lab
ONLY=" $* "
judge() {  # name, file, extra keys...
  local name=$1 file=$2; shift 2
  [[ "$ONLY" == "  " || "$ONLY" == *" $name "* ]] || return 0
  $NAO_LAB mode=evaluate sim=simspark behaviour.file=$file evaluate.trials=200 "$@" \
    hydra.run.dir=experiments/simspark/$name/noisy_200
  $NAO_LAB mode=evaluate sim=simspark behaviour.file=$file evaluate.trials=16 evaluate.noise_joint=0 \
    evaluate.noise_command=0 "$@" hydra.run.dir=experiments/simspark/$name/starts_16
}
judge getup_pybullet_back experiments/getup/best_getup_a.xml
judge getup_mujoco_front experiments/getup/run_mujoco_front_margin/result.xml
judge getup_mujoco_back experiments/getup/run_mujoco_back_margin/result.xml
judge kick_mujoco experiments/kick/best_kick.xml task=kick
# searches that carry over (README "Searches that carry over"): the MuJoCo back get-up's stage two again,
# under the world's noise (and 4x the command noise), on two engines (and 4x the command noise)
judge getup_mujoco_back_world experiments/getup/run_mujoco_back_world/result.xml
judge getup_mujoco_back_world_cmd experiments/getup/run_mujoco_back_world_cmd/result.xml
judge getup_ensemble_back experiments/getup/run_ensemble_back/result.xml
judge getup_ensemble_back_cmd experiments/getup/run_ensemble_back_cmd/result.xml
# a get-up faster than FC Portugal's (issue 28, item 4): the server-made back get-up searched on MuJoCo
# under the world's noise and 4x the command noise with a 0.9 s time floor
judge getup_mujoco_back_fast experiments/getup/run_mujoco_back_fast/result.xml
judge getup_mujoco_front_fast experiments/getup/run_mujoco_front_fast/result.xml
# the front one's last stage on the server (experiment=getup_simspark_front, 0.9 s floor, 40 generations)
judge getup_simspark_front_fast experiments/getup/run_simspark_front_fast/result.xml
