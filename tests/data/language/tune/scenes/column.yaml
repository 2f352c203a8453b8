# A column of four blocks going straight away from the robot along x = 0, 12 cm apart:
# c1 green (nearest the robot, y = 0.54), c2 red (0.66), c3 green (0.78), c4 blue (farthest, 0.90).
# Beside each block, 18-20 cm to the side: a red can u2 right of c1, a white cup u1 left of c2,
# a blue bowl u4 right of c3 and a black mug u3 left of c4. No other blocks.
surface: ground
objects:
  - {id: c1, name: block, color: green, at: [0.00, 0.54]}
  - {id: c2, name: block, color: red, at: [0.00, 0.66]}
  - {id: c3, name: block, color: green, at: [0.00, 0.78]}
  - {id: c4, name: block, color: blue, at: [0.00, 0.90]}
  - {id: u1, name: cup, color: white, at: [-0.18, 0.66]}
  - {id: u2, name: can, color: red, at: [0.18, 0.54]}
  - {id: u3, name: mug, color: black, at: [-0.20, 0.90]}
  - {id: u4, name: bowl, color: blue, at: [0.20, 0.78]}
