# Things lined up so that "between" has clear answers.
# Middle line (y 0.72), robot's left to right: w1 white cup (-0.26), w2 red block (-0.14),
# w3 blue mug (0.00), w4 green block (0.125), w5 red cup (0.25).
# Back (y 0.88): w6 brown box (-0.19), w7 yellow block (0.00), w8 white box (0.19).
# Front (y 0.55): w9 green bowl (-0.18), w10 red apple (0.00), w11 blue bowl (0.18).
# Along x = 0 from the robot: apple w10, mug w3, yellow block w7.
surface: ground
objects:
  - {id: w1, name: cup, color: white, at: [-0.26, 0.72]}
  - {id: w2, name: block, color: red, at: [-0.14, 0.72]}
  - {id: w3, name: mug, color: blue, at: [0.00, 0.72]}
  - {id: w4, name: block, color: green, at: [0.125, 0.72]}
  - {id: w5, name: cup, color: red, material: plastic, at: [0.25, 0.72]}
  - {id: w6, name: box, color: brown, at: [-0.19, 0.88]}
  - {id: w7, name: block, color: yellow, at: [0.00, 0.88]}
  - {id: w8, name: box, color: white, at: [0.19, 0.88]}
  - {id: w9, name: bowl, color: green, at: [-0.18, 0.55]}
  - {id: w10, name: apple, color: red, at: [0.00, 0.55]}
  - {id: w11, name: bowl, color: blue, at: [0.18, 0.55]}
