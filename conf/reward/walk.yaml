# task=walk's own reward (the default while reward= is not given): walk_speed, eq. W.1.
defaults:
  - walk_speed
