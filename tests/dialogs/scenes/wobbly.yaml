# Property words: a red can and a red bowl are taught "wobbly"; the red block was never shown.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.20, 0.70]}
  - {id: g1, name: block, color: green, at: [0.20, 0.70]}
  - {id: c1, name: can, color: red, at: [0.0, 0.62]}
  - {id: c2, name: can, color: green, at: [0.10, 0.86]}
  - {id: w1, name: bowl, color: red, at: [-0.12, 0.88]}
  - {id: b1, name: box, color: white, at: [0.28, 0.88], size: [0.16, 0.16, 0.07]}
