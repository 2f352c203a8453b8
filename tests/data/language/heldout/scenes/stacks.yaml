# Three stacks of differently coloured blocks and three loose blocks on the floor.
# Stack A at (-0.20, 0.70): s1 green on the floor, s2 red on top of it.
# Stack B at (0.00, 0.78), three high: s3 white at the bottom, s4 yellow in the middle,
# s5 blue on top.
# Stack C at (0.20, 0.70): s6 red on the floor, s7 green on top of it.
# Loose blocks: s8 orange (-0.05, 0.58), s9 purple (0.12, 0.56), s10 pink (-0.22, 0.88).
surface: ground
objects:
  - {id: s1, name: block, color: green, at: [-0.20, 0.70]}
  - {id: s2, name: block, color: red, on: s1}
  - {id: s3, name: block, color: white, at: [0.00, 0.78]}
  - {id: s4, name: block, color: yellow, on: s3}
  - {id: s5, name: block, color: blue, on: s4}
  - {id: s6, name: block, color: red, at: [0.20, 0.70]}
  - {id: s7, name: block, color: green, on: s6}
  - {id: s8, name: block, color: orange, at: [-0.05, 0.58]}
  - {id: s9, name: block, color: purple, at: [0.12, 0.56]}
  - {id: s10, name: block, color: pink, at: [-0.22, 0.88]}
