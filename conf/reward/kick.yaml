# task=kick's own reward (the default while reward= is not given): kick_slot_gated, eq. 6.3.
defaults:
  - kick_slot_gated
