# Fig. 12a-like teaching setup with other positions and the catalogue's default box size.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.25, 0.58]}
  - {id: g1, name: block, color: green, at: [-0.10, 0.62]}
  - {id: r2, name: block, color: red, at: [0.04, 0.57]}
  - {id: g2, name: block, color: green, at: [0.20, 0.60]}
  - {id: bb, name: box, color: brown, at: [-0.15, 0.82]}
  - {id: wb, name: box, color: white, at: [0.15, 0.82]}
