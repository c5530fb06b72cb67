# task=getup's own reward (the default while reward= is not given): getup_discounted, eq. 5.7.
defaults:
  - getup_discounted
