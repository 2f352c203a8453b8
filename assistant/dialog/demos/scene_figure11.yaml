# Paper Fig. 10b / 11: five blocks; two red blocks stacked, a yellow block in front of a blue one.
surface: ground
objects:
  - {id: o4, name: block, color: red, at: [-0.16, 0.72]}
  - {id: o1, name: block, color: red, on: o4}
  - {id: o2, name: block, color: green, at: [0.17, 0.70]}
  - {id: o5, name: block, color: blue, at: [0.0, 0.82]}
  - {id: o3, name: block, color: yellow, at: [0.02, 0.66]}
