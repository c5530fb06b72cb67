#!/usr/bin/env bash
# mode=evaluate of FC Portugal's SimSpark-tuned get-ups for r0..r4, both falls, as one multirun grid
# (Hydra's joblib launcher: the jobs share the cores), judged as FC Portugal does on the server
# (experiment=fcp_getup: the fall, its Get_Up state 0, its linear slot engine, its harmonised
# Zero_Bent_Knees, the server's own self-collision test), then the grid's table (mode=summarise).
# SIM=mujoco for the other engine. Results: experiments/getup/fcp[_<sim>]/r<N>_Get_Up_<Fall>/evaluation.json,
# and summary.md / summary.csv beside them. Needs ../shared.
set -euo pipefail
cd "$(dirname "$0")/../.."
TRIALS=${TRIALS:-200}
SIM=${SIM:-pybullet}
OUT=experiments/getup/fcp$([ "$SIM" = pybullet ] || echo "_$SIM")
.venv/bin/nao-lab -m mode=evaluate experiment=fcp_getup robot=nao0,nao1,nao2,nao3,nao4 task.fall=back,front \
  sim=$SIM evaluate.trials=$TRIALS "$@" hydra.sweep.dir=$OUT 'hydra.sweep.subdir="r${robot.type_id}_Get_Up_${nao_lab.title:${task.fall}}"'
.venv/bin/nao-lab mode=summarise summarise.dir=$OUT hydra.run.dir=$OUT/.summarise
