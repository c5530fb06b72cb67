# NAO type 1: longer legs and arms (thigh -0.05832, ankle -0.07332, elbow 0.10664).
defaults:
  - /schema/robot@_here_
type_id: 1   # heterogeneous type, 0..4
