# Look-alikes placed symmetrically, for robot versus speaker viewpoint (the speaker stands across
# the table, at large y, facing the robot: the speaker's left is the robot's right).
# v1 red block (-0.22, 0.58): robot's left, near the robot.  v2 red block (0.22, 0.58): robot's
# right, near the robot.  v3 blue block (-0.22, 0.86): robot's left, near the speaker.
# v4 blue block (0.22, 0.86): robot's right, near the speaker.
# v5 white cup (-0.09, 0.72) and v6 white cup (0.09, 0.72) in the middle; v7 green bowl
# (0.00, 0.55) nearest the robot; v8 brown jar (0.00, 0.88) nearest the speaker.
surface: ground
objects:
  - {id: v1, name: block, color: red, at: [-0.22, 0.58]}
  - {id: v2, name: block, color: red, at: [0.22, 0.58]}
  - {id: v3, name: block, color: blue, at: [-0.22, 0.86]}
  - {id: v4, name: block, color: blue, at: [0.22, 0.86]}
  - {id: v5, name: cup, color: white, at: [-0.09, 0.72]}
  - {id: v6, name: cup, color: white, at: [0.09, 0.72]}
  - {id: v7, name: bowl, color: green, at: [0.00, 0.55]}
  - {id: v8, name: jar, color: brown, at: [0.00, 0.88]}
