# NAO type 0: the standard robot (4.6071 kg, head 0.54 m above ground in the zero pose).
defaults:
  - /schema/robot@_here_
type_id: 0   # heterogeneous type, 0..4 (rcssserver3d naorobottypes.rb)
