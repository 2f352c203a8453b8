# Tidy up cannot finish: one red block to put away, but only one green block to stack.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.20, 0.58]}
  - {id: g1, name: block, color: green, at: [0.12, 0.60]}
  - {id: wb, name: box, color: white, at: [-0.10, 0.83]}
