# Two groups of three blocks, one on each side of the table, each laid out on a diagonal so its
# middle block is the middle one both across (8 cm steps) and in depth (12 cm steps); a white
# cup sits alone in the centre, 14 cm or more from every block.
# Left group: g1 small red (3.5 cm, front, -0.30/0.60), g2 blue (-0.22/0.72), g3 big red
# (6.5 cm, back, -0.14/0.84).
# Right group: h1 green (front, 0.14/0.62), h2 red (0.22/0.74), h3 blue (back, 0.30/0.86).
# Cup p1 at (0.00, 0.70); the groups are 28 cm apart.
surface: ground
objects:
  - {id: g1, name: block, color: red, size: [0.035, 0.035, 0.035], at: [-0.30, 0.60]}
  - {id: g2, name: block, color: blue, at: [-0.22, 0.72]}
  - {id: g3, name: block, color: red, size: [0.065, 0.065, 0.065], at: [-0.14, 0.84]}
  - {id: h1, name: block, color: green, at: [0.14, 0.62]}
  - {id: h2, name: block, color: red, at: [0.22, 0.74]}
  - {id: h3, name: block, color: blue, at: [0.30, 0.86]}
  - {id: p1, name: cup, color: white, at: [0.00, 0.70]}
