# Paper Fig. 12c-like setup: cuboid and triangular blocks of mixed colours (sort by shape).
surface: ground
objects:
  - {id: c1, name: block, shape: cuboid, color: red, at: [-0.22, 0.60]}
  - {id: c2, name: block, shape: cuboid, color: green, at: [0.08, 0.58]}
  - {id: t1, name: block, shape: triangular, color: red, at: [-0.06, 0.64]}
  - {id: t2, name: block, shape: triangular, color: blue, at: [0.23, 0.64]}
  - {id: bb, name: box, color: brown, at: [-0.16, 0.83], size: [0.16, 0.16, 0.07]}
  - {id: wb, name: box, color: white, at: [0.15, 0.83], size: [0.16, 0.16, 0.07]}
