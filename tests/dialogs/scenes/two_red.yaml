# Two red blocks left and right, a green block and a white box between them.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.20, 0.70]}
  - {id: r2, name: block, color: red, at: [0.20, 0.70]}
  - {id: g1, name: block, color: green, at: [0.0, 0.60]}
  - {id: g2, name: block, color: green, at: [0.08, 0.84]}
  - {id: b1, name: box, color: white, at: [-0.05, 0.82], size: [0.16, 0.16, 0.07]}
