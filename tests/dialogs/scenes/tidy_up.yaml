# Tidy up: two red blocks to put away, two green blocks to stack, a white box.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.25, 0.57]}
  - {id: g1, name: block, color: green, at: [-0.10, 0.62]}
  - {id: r2, name: block, color: red, at: [0.05, 0.57]}
  - {id: g2, name: block, color: green, at: [0.20, 0.62]}
  - {id: wb, name: box, color: white, at: [-0.12, 0.83]}
