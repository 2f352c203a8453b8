# Sort by shape: cuboid and triangular blocks of mixed colours.
surface: ground
objects:
  - {id: t1, name: block, shape: triangular, color: yellow, at: [-0.25, 0.60]}
  - {id: c1, name: block, shape: cuboid, color: yellow, at: [-0.11, 0.56]}
  - {id: t2, name: block, shape: triangular, color: green, at: [0.03, 0.62]}
  - {id: c2, name: block, shape: cuboid, color: blue, at: [0.16, 0.57]}
  - {id: bb, name: box, color: brown, at: [-0.15, 0.82]}
  - {id: wb, name: box, color: white, at: [0.15, 0.82]}
