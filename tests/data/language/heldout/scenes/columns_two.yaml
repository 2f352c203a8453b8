# Two columns of blocks running away from the robot.
# Left column (x = -0.15), nearest first: k1 red (y 0.53), k2 green (0.66), k3 red (0.79),
# k4 blue (0.92).
# Right column (x = 0.15), nearest first: k5 yellow (0.56), k6 red (0.72), k7 green (0.88).
# A white cup k8 stands between the columns at the front (0.00, 0.56).
surface: ground
objects:
  - {id: k1, name: block, color: red, at: [-0.15, 0.53]}
  - {id: k2, name: block, color: green, at: [-0.15, 0.66]}
  - {id: k3, name: block, color: red, at: [-0.15, 0.79]}
  - {id: k4, name: block, color: blue, at: [-0.15, 0.92]}
  - {id: k5, name: block, color: yellow, at: [0.15, 0.56]}
  - {id: k6, name: block, color: red, at: [0.15, 0.72]}
  - {id: k7, name: block, color: green, at: [0.15, 0.88]}
  - {id: k8, name: cup, color: white, at: [0.00, 0.56]}
