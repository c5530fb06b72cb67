#!/usr/bin/env bash
# mode=evaluate of FC Portugal's SimSpark-tuned get-ups for r0..r4, judged as FC Portugal does
# (experiment=fcp_getup: its linear slot engine, Zero_Bent_Knees, the server's own self-collision
# test). Results: experiments/getup/fcp/r<N>_<file>/evaluation.json. Needs ../shared.
set -euo pipefail
cd "$(dirname "$0")/../.."
TRIALS=${TRIALS:-200}
for t in 0 1 2 3 4; do
  for f in Get_Up_Back Get_Up_Front; do
    fall=$([ "$f" = Get_Up_Back ] && echo back || echo front)
    .venv/bin/nao-lab mode=evaluate experiment=fcp_getup robot=nao$t task.fall=$fall \
      behaviour.file=../shared/fcp/behaviors/slot/r$t/$f.xml evaluate.trials=$TRIALS "$@" \
      hydra.run.dir=experiments/getup/fcp/r${t}_${f}
  done
done
