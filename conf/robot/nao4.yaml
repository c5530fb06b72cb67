# NAO type 4: type-0 body plus a toe joint per leg (lleg7/rleg7, 24 hinges).
defaults:
  - /schema/robot@_here_
type_id: 4   # heterogeneous type, 0..4
