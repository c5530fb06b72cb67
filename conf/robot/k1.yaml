# The Booster K1 of the league's 2026 server (RCSSServerMJ), read from its installed MJCF.
defaults:
  - /schema/robot_league@_here_
  - override /sim@_global_.sim: league_mujoco  # its own engine unless the command line names one (sim=league: the real server)
model: K1   # the server's robot model (rcsssmj/resources/robots/<model>/robot.xml): T1 | K1
