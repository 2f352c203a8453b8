# A 3x3 grid of blocks (rows 13 cm apart, columns 13 cm apart) with a white mug to its right.
# Front row (y 0.58): red, blue, green. Middle row (y 0.71): yellow, red, blue.
# Back row (y 0.84): green, yellow, red. Reds lie on the diagonal front-left to back-right.
surface: ground
objects:
  - {id: ga1, name: block, color: red, at: [-0.18, 0.58]}
  - {id: ga2, name: block, color: blue, at: [-0.05, 0.58]}
  - {id: ga3, name: block, color: green, at: [0.08, 0.58]}
  - {id: ga4, name: block, color: yellow, at: [-0.18, 0.71]}
  - {id: ga5, name: block, color: red, at: [-0.05, 0.71]}
  - {id: ga6, name: block, color: blue, at: [0.08, 0.71]}
  - {id: ga7, name: block, color: green, at: [-0.18, 0.84]}
  - {id: ga8, name: block, color: yellow, at: [-0.05, 0.84]}
  - {id: ga9, name: block, color: red, at: [0.08, 0.84]}
  - {id: ga10, name: mug, color: white, at: [0.23, 0.71]}
