# Sort by size: two small (3.5 cm) and two large (6 cm) blocks of mixed colours, two 20 x 16 cm boxes
# (a 6 cm block needs more room than the default 15 x 12 cm box leaves the open gripper).
surface: ground
objects:
  - {id: s1, name: block, color: red, size: [0.035, 0.035, 0.035], at: [-0.24, 0.58]}
  - {id: l1, name: block, color: blue, size: [0.06, 0.06, 0.055], at: [-0.09, 0.60]}
  - {id: s2, name: block, color: green, size: [0.035, 0.035, 0.035], at: [0.05, 0.57]}
  - {id: l2, name: block, color: red, size: [0.06, 0.06, 0.055], at: [0.20, 0.59]}
  - {id: bb, name: box, color: brown, size: [0.20, 0.16, 0.07], at: [-0.15, 0.82]}
  - {id: wb, name: box, color: white, size: [0.20, 0.16, 0.07], at: [0.15, 0.82]}
