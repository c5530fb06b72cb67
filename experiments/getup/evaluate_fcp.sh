#!/usr/bin/env bash
# mode=evaluate of FC Portugal's SimSpark-tuned get-ups for r0..r4, judged as FC Portugal does
# on the server (experiment=fcp_getup: the fall, its Get_Up state 0, its linear slot engine, its
# harmonised Zero_Bent_Knees, the server's own self-collision test). SIM=mujoco for the other
# engine. Results: experiments/getup/fcp[_<sim>]/r<N>_<file>/evaluation.json. Needs ../shared.
set -euo pipefail
cd "$(dirname "$0")/../.."
TRIALS=${TRIALS:-200}
SIM=${SIM:-pybullet}
OUT=experiments/getup/fcp$([ "$SIM" = pybullet ] || echo "_$SIM")
for t in 0 1 2 3 4; do
  for f in Get_Up_Back Get_Up_Front; do
    fall=$([ "$f" = Get_Up_Back ] && echo back || echo front)
    .venv/bin/nao-lab mode=evaluate experiment=fcp_getup robot=nao$t task.fall=$fall sim=$SIM \
      behaviour.file=../shared/fcp/behaviors/slot/r$t/$f.xml evaluate.trials=$TRIALS "$@" \
      hydra.run.dir=$OUT/r${t}_${f}
  done
done
