# Two rows of look-alike blocks, all default 5 cm wooden cubes.
# Front row (y = 0.58, nearest the robot), left to right: f1 red, f2 blue, f3 red, f4 green.
# Back row (y = 0.82), left to right: k1 blue, k2 red, k3 yellow.
# The rows interleave along x (every block 8 cm from its x neighbours), so "the Nth block from
# the left" over all blocks is well defined; the front row has no single middle block, the
# back row's middle is k2.
surface: ground
objects:
  - {id: f1, name: block, color: red, at: [-0.24, 0.58]}
  - {id: f2, name: block, color: blue, at: [-0.08, 0.58]}
  - {id: f3, name: block, color: red, at: [0.08, 0.58]}
  - {id: f4, name: block, color: green, at: [0.24, 0.58]}
  - {id: k1, name: block, color: blue, at: [-0.16, 0.82]}
  - {id: k2, name: block, color: red, at: [0.00, 0.82]}
  - {id: k3, name: block, color: yellow, at: [0.16, 0.82]}
