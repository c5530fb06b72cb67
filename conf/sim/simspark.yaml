# The NAO's league server itself as the engine: rcssserver3d 0.7.3 as ../shared/simspark/build.sh builds it
# (sync mode, no real time, no referee, ground truth in the vision). nao-lab starts one for each world on free
# ports and plays its agent and trainer protocols (nao_lab/sim/simspark_sim.py): the judge of a NAO skill,
# `nao-lab mode=evaluate sim=simspark behaviour.file=...`. Not built here: `make simspark` (about 10 min).
defaults:
  - /schema/sim/simspark@_here_
engine: simspark    # the physics engine (nao_lab/sim/engines.py): the real server
root: null          # its build's ROOT or install prefix; null: $SIMSPARK_ROOT, .venv/simspark (make simspark), $TMPDIR/simspark
start_timeout: 60.0 # s a server has to listen on its ports (a loaded machine starts it in 1-3 s)
