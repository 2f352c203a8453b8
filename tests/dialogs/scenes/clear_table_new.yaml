# Clear another table: other objects (a yellow block, a blue cup, a green can), a white box elsewhere.
surface: table
table_height: 0.4
objects:
  - {id: y1, name: block, color: yellow, at: [-0.24, 0.57]}
  - {id: c1, name: cup, color: blue, at: [-0.06, 0.58]}
  - {id: n1, name: can, color: green, size: [0.052, 0.052, 0.06], at: [0.12, 0.57]}
  - {id: wb, name: box, color: white, at: [-0.12, 0.83]}
