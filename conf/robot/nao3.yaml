# NAO type 3: longer legs and arms, wider hips (hip x 0.072954).
defaults:
  - /schema/robot@_here_
type_id: 3   # heterogeneous type, 0..4
