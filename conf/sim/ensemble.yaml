# Several NAO engines as one (nao_lab/sim/ensemble.py): each trial plays on one member, drawn from the
# trial's seed, so a search judged so cannot lean on one engine's quirks (issue 28; experiments/simspark/
# README.md measures what it buys). Each member plays as its preset file (conf/sim/<engine>.yaml) says.
defaults:
  - /schema/sim/ensemble@_here_
engine: ensemble              # the physics engine (nao_lab/sim/engines.py)
members: [mujoco, pybullet]   # the engines a trial is drawn from, equally often
