# Nothing to sort by size: three blocks of one size (5 cm), two boxes.
surface: ground
objects:
  - {id: a1, name: block, color: red, at: [-0.22, 0.58]}
  - {id: a2, name: block, color: blue, at: [-0.02, 0.60]}
  - {id: a3, name: block, color: green, at: [0.18, 0.57]}
  - {id: bb, name: box, color: brown, at: [-0.15, 0.82]}
  - {id: wb, name: box, color: white, at: [0.15, 0.82]}
