# NAO type 2: type-0 body, faster ankle pitch (8.80667 rad/s) and slower ankle roll (3.47234 rad/s).
defaults:
  - /schema/robot@_here_
type_id: 2   # heterogeneous type, 0..4
