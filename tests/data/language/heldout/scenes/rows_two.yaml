# Two rows of look-alike blocks on the floor (all 5 cm wooden cubes).
# Back row (y = 0.82, far from the robot), robot's left to right: r1 red, r2 blue, r3 red,
# r4 green, r5 yellow (x = -0.26, -0.13, 0.00, 0.13, 0.26).
# Front row (y = 0.60, near the robot), left to right: r6 blue, r7 yellow, r8 white, r9 red
# (x = -0.168, -0.056, 0.056, 0.168). The front row has four blocks, so it has no single middle.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.26, 0.82]}
  - {id: r2, name: block, color: blue, at: [-0.13, 0.82]}
  - {id: r3, name: block, color: red, at: [0.00, 0.82]}
  - {id: r4, name: block, color: green, at: [0.13, 0.82]}
  - {id: r5, name: block, color: yellow, at: [0.26, 0.82]}
  - {id: r6, name: block, color: blue, at: [-0.168, 0.60]}
  - {id: r7, name: block, color: yellow, at: [-0.056, 0.60]}
  - {id: r8, name: block, color: white, at: [0.056, 0.60]}
  - {id: r9, name: block, color: red, at: [0.168, 0.60]}
