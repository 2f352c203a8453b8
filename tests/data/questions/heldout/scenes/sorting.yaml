# Half-sorted blocks on the floor.
# Back left: red plastic box x1 holding a green block (x1a) and a blue block (x1b).
# Back right: blue wooden box x2 holding a red block (x2a) and a yellow block (x2b).
# Front row (y = 0.58), left to right: green cube f1, red triangular block f2, blue cube f3,
# white cylinder block f4.
surface: ground
objects:
  - {id: x1, name: box, color: red, material: plastic, at: [-0.17, 0.80]}
  - {id: x1a, name: block, color: green, on: x1}
  - {id: x1b, name: block, color: blue, on: x1}
  - {id: x2, name: box, color: blue, material: wood, at: [0.17, 0.80]}
  - {id: x2a, name: block, color: red, on: x2}
  - {id: x2b, name: block, color: yellow, on: x2}
  - {id: f1, name: block, color: green, at: [-0.22, 0.58]}
  - {id: f2, name: block, color: red, shape: triangular, at: [-0.07, 0.58]}
  - {id: f3, name: block, color: blue, at: [0.08, 0.58]}
  - {id: f4, name: block, color: white, shape: cylinder, at: [0.22, 0.58]}
