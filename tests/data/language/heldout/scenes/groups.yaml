# Three separate groups of objects.
# Left group of blocks: g1 red (-0.27, 0.62), g2 blue (-0.12, 0.62), g3 green (-0.21, 0.75).
# Right group of blocks: g4 red (0.12, 0.62), g5 yellow (0.27, 0.62), g6 blue (0.21, 0.75).
# Back group in a line (y 0.89): g7 black mug (-0.13), g8 white cup (0.00), g9 silver can (0.13).
surface: ground
objects:
  - {id: g1, name: block, color: red, at: [-0.27, 0.62]}
  - {id: g2, name: block, color: blue, at: [-0.12, 0.62]}
  - {id: g3, name: block, color: green, at: [-0.21, 0.75]}
  - {id: g4, name: block, color: red, at: [0.12, 0.62]}
  - {id: g5, name: block, color: yellow, at: [0.27, 0.62]}
  - {id: g6, name: block, color: blue, at: [0.21, 0.75]}
  - {id: g7, name: mug, color: black, at: [-0.13, 0.89]}
  - {id: g8, name: cup, color: white, at: [0.00, 0.89]}
  - {id: g9, name: can, color: silver, at: [0.13, 0.89]}
