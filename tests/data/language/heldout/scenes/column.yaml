# A column of five small (4 cm) blocks going straight away from the robot at x = 0.04,
# nearest first: c1 green (y 0.50), c2 red (0.605), c3 blue (0.71), c4 red (0.815),
# c5 yellow (0.92). To the robot's left of the column: c6 white mug (-0.20, 0.62) near the
# robot and c7 red cup (-0.20, 0.82) farther away. To the right: c8 blue bucket (0.22, 0.72)
# with c9, an orange, inside it.
surface: ground
objects:
  - {id: c1, name: block, color: green, size: [0.04, 0.04, 0.04], at: [0.04, 0.50]}
  - {id: c2, name: block, color: red, size: [0.04, 0.04, 0.04], at: [0.04, 0.605]}
  - {id: c3, name: block, color: blue, size: [0.04, 0.04, 0.04], at: [0.04, 0.71]}
  - {id: c4, name: block, color: red, size: [0.04, 0.04, 0.04], at: [0.04, 0.815]}
  - {id: c5, name: block, color: yellow, size: [0.04, 0.04, 0.04], at: [0.04, 0.92]}
  - {id: c6, name: mug, color: white, at: [-0.20, 0.62]}
  - {id: c7, name: cup, color: red, material: plastic, at: [-0.20, 0.82]}
  - {id: c8, name: bucket, color: blue, at: [0.22, 0.72]}
  - {id: c9, name: orange, color: orange, on: c8}
