# The league's 2026 server itself as the engine: nao-lab starts an rcssservermj for each world
# (sync mode, no real time, no render, free ports; nao_lab/sim/league_server.py), places the robot by
# its monitor and plays the agent's protocol. The judge of a league robot's skill: mode=evaluate sim=league.
defaults:
  - league_mujoco
  - _self_
world: server     # the real server (the rest as the in-process world: the same model and gains)
