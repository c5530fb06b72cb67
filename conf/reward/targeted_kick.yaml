# task=targeted_kick's own reward (the default while reward= is not given): target_distance, eq. 7.2.
defaults:
  - target_distance
