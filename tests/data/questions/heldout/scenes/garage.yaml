# Odds and ends on the floor.
# Back left: gray metal bucket q1 holding a roll of black tape (q1a).
# Back middle: a silver can n1 (9 cm).  Back right: a tall yellow can n2 (12 cm).
# Front left: a black plastic bag g1.  Front middle: a roll of blue tape k1.
# Front right: a brown box x1 holding a red block (x1a) and a roll of white tape (x1b).
surface: ground
objects:
  - {id: q1, name: bucket, color: gray, material: metal, at: [-0.18, 0.81]}
  - {id: q1a, name: tape, color: black, on: q1}
  - {id: n1, name: can, color: silver, at: [0.02, 0.84]}
  - {id: n2, name: can, color: yellow, size: [0.052, 0.052, 0.12], at: [0.20, 0.84]}
  - {id: g1, name: bag, color: black, material: plastic, at: [-0.20, 0.57]}
  - {id: k1, name: tape, color: blue, at: [0.00, 0.57]}
  - {id: x1, name: box, color: brown, at: [0.20, 0.60]}
  - {id: x1a, name: block, color: red, on: x1}
  - {id: x1b, name: tape, color: white, on: x1}
