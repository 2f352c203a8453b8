# Look-alike blocks on the floor.
# Front row (y ~ 0.62), left to right: a big red cube b1 (6 cm), a small red foam cube b2
# (3.5 cm), a red triangular block b3, a blue cube b4, a light blue cube b5.
# Back row (y ~ 0.84), left to right: a green cylinder block b6, a dark green cube b7, a blue
# plastic triangular block b8, and a white box x1 holding a yellow block (x1a).
surface: ground
objects:
  - {id: b1, name: block, color: red, size: [0.06, 0.06, 0.06], at: [-0.25, 0.62]}
  - {id: b2, name: block, color: red, material: foam, size: [0.035, 0.035, 0.035], at: [-0.13, 0.62]}
  - {id: b3, name: block, color: red, shape: triangular, at: [-0.01, 0.63]}
  - {id: b4, name: block, color: blue, at: [0.11, 0.61]}
  - {id: b5, name: block, color: light blue, at: [0.23, 0.62]}
  - {id: b6, name: block, color: green, shape: cylinder, at: [-0.24, 0.84]}
  - {id: b7, name: block, color: dark green, at: [-0.11, 0.85]}
  - {id: b8, name: block, color: blue, shape: triangular, material: plastic, at: [0.02, 0.84]}
  - {id: x1, name: box, color: white, at: [0.20, 0.84]}
  - {id: x1a, name: block, color: yellow, on: x1}
