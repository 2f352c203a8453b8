# No red block here: a green block is the only block, beside a red can, a blue bowl and a white box
# (after "keystone" was taught on red blocks, "the keystone" fits the green block only weakly).
surface: ground
objects:
  - {id: g1, name: block, color: green, at: [0.0, 0.64]}
  - {id: c1, name: can, color: red, at: [-0.20, 0.70]}
  - {id: w1, name: bowl, color: blue, at: [-0.12, 0.88]}
  - {id: b1, name: box, color: white, at: [0.22, 0.82], size: [0.16, 0.16, 0.07]}
