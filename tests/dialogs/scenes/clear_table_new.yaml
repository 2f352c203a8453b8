# Clear another table: other objects (a yellow block, a short blue cup, a short green can), a white box
# elsewhere (an 8 cm cup stands above the 7 cm box and was once read outside it, see docs/TASKS.md).
surface: table
table_height: 0.4
objects:
  - {id: y1, name: block, color: yellow, at: [-0.24, 0.57]}
  - {id: c1, name: cup, color: blue, size: [0.055, 0.055, 0.06], at: [-0.06, 0.58]}
  - {id: n1, name: can, color: green, size: [0.052, 0.052, 0.06], at: [0.12, 0.57]}
  - {id: wb, name: box, color: white, at: [-0.12, 0.83]}
