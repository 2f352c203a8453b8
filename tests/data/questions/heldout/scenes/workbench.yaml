# Blocks on the floor.
# Front row (y = 0.58), left to right: red w1, green w2, blue w3, yellow w4, purple w5 (5 cm cubes).
# Back left (-0.16, 0.83): a stack of three -- orange a1 (bottom), white a2, black foam a3 (top).
# Back right (0.14, 0.83): a stack of two -- pink cuboid b1 (bottom), light blue cylinder b2 (top).
surface: ground
objects:
  - {id: w1, name: block, color: red, at: [-0.24, 0.58]}
  - {id: w2, name: block, color: green, at: [-0.12, 0.58]}
  - {id: w3, name: block, color: blue, at: [0.00, 0.58]}
  - {id: w4, name: block, color: yellow, at: [0.12, 0.58]}
  - {id: w5, name: block, color: purple, at: [0.24, 0.58]}
  - {id: a1, name: block, color: orange, at: [-0.16, 0.83]}
  - {id: a2, name: block, color: white, on: a1}
  - {id: a3, name: block, color: black, material: foam, on: a2}
  - {id: b1, name: block, color: pink, at: [0.14, 0.83]}
  - {id: b2, name: block, color: light blue, shape: cylinder, on: b1}
