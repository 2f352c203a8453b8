# Paper Fig. 12a: two red and two green blocks, a brown box and a white box (teaching "sort").
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.22, 0.62]}
  - {id: r2, name: block, color: red, at: [0.06, 0.60]}
  - {id: g1, name: block, color: green, at: [-0.08, 0.66]}
  - {id: g2, name: block, color: green, at: [0.22, 0.64]}
  - {id: bb, name: box, color: brown, at: [-0.16, 0.82], size: [0.16, 0.16, 0.07]}
  - {id: wb, name: box, color: white, at: [0.14, 0.82], size: [0.16, 0.16, 0.07]}
