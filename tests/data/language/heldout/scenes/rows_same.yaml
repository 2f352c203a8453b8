# Two rows of identical-looking blocks: five red cubes in the back row (y = 0.84) and four blue
# cubes in the front row (y = 0.60), plus one green block standing alone at the front right.
# Back row, robot's left to right: q1..q5 at x = -0.26, -0.13, 0.00, 0.13, 0.26.
# Front row, left to right: q6..q9 at x = -0.27, -0.15, -0.03, 0.09.
# q10 green block at (0.25, 0.58), to the right of the front row.
surface: ground
objects:
  - {id: q1, name: block, color: red, at: [-0.26, 0.84]}
  - {id: q2, name: block, color: red, at: [-0.13, 0.84]}
  - {id: q3, name: block, color: red, at: [0.00, 0.84]}
  - {id: q4, name: block, color: red, at: [0.13, 0.84]}
  - {id: q5, name: block, color: red, at: [0.26, 0.84]}
  - {id: q6, name: block, color: blue, at: [-0.27, 0.60]}
  - {id: q7, name: block, color: blue, at: [-0.15, 0.60]}
  - {id: q8, name: block, color: blue, at: [-0.03, 0.60]}
  - {id: q9, name: block, color: blue, at: [0.09, 0.60]}
  - {id: q10, name: block, color: green, at: [0.25, 0.58]}
