# Containers on the floor.
# Front left: red wooden box x1 holding a blue block (x1a) and a roll of yellow tape (x1b).
# Front right: white box x2, empty.
# Back left: green bucket q1 holding a silver can (q1a).
# Back middle: a blue bowl w1 holding a white mug (w1a).
# Back right: a brown fabric bag g1 on its own.
surface: ground
objects:
  - {id: x1, name: box, color: red, material: wood, at: [-0.16, 0.61]}
  - {id: x1a, name: block, color: blue, on: x1}
  - {id: x1b, name: tape, color: yellow, on: x1}
  - {id: x2, name: box, color: white, at: [0.17, 0.61]}
  - {id: q1, name: bucket, color: green, at: [-0.20, 0.84]}
  - {id: q1a, name: can, color: silver, on: q1}
  - {id: w1, name: bowl, color: blue, size: [0.16, 0.16, 0.06], at: [0.02, 0.84]}
  - {id: w1a, name: mug, color: white, on: w1}
  - {id: g1, name: bag, color: brown, at: [0.24, 0.88]}
