# Three stacks of differently coloured blocks plus two single blocks and a cup.
# Stack A at (-0.18, 0.62): a1 red (bottom), a2 green, a3 blue (top) -- the tall stack.
# Stack B at (0.06, 0.64): b1 yellow (bottom), b2 red (top).
# Stack C at (-0.04, 0.86): d1 green (bottom), d2 yellow (top).
# Single blocks on the floor: e1 green (front right), e2 blue (back right).
# A white cup w1 at the back left.
surface: ground
objects:
  - {id: a1, name: block, color: red, at: [-0.18, 0.62]}
  - {id: a2, name: block, color: green, on: a1}
  - {id: a3, name: block, color: blue, on: a2}
  - {id: b1, name: block, color: yellow, at: [0.06, 0.64]}
  - {id: b2, name: block, color: red, on: b1}
  - {id: d1, name: block, color: green, at: [-0.04, 0.86]}
  - {id: d2, name: block, color: yellow, on: d1}
  - {id: e1, name: block, color: green, at: [0.24, 0.58]}
  - {id: e2, name: block, color: blue, at: [0.22, 0.84]}
  - {id: w1, name: cup, color: white, at: [-0.24, 0.86]}
