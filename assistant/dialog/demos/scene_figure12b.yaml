# Paper Fig. 12b-like new setup: other colours, three of one colour.
surface: ground
objects:
  - {id: y1, name: block, color: yellow, at: [-0.24, 0.60]}
  - {id: y2, name: block, color: yellow, at: [0.02, 0.70]}
  - {id: y3, name: block, color: yellow, at: [0.24, 0.62]}
  - {id: u1, name: block, color: blue, at: [-0.08, 0.58]}
  - {id: u2, name: block, color: blue, at: [0.12, 0.56]}
  - {id: bb, name: box, color: brown, at: [-0.16, 0.83], size: [0.16, 0.16, 0.07]}
  - {id: wb, name: box, color: white, at: [0.15, 0.83], size: [0.16, 0.16, 0.07]}
