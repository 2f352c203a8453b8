# An L of blocks: a front row of 5 along y 0.56 (x -0.24 .. 0.20) and a column of 3 more going
# back from its left end at x -0.24 (the corner block lb1 belongs to both). A white bowl holding
# a red block stands inside the L, to the back right.
surface: ground
objects:
  - {id: lb1, name: block, color: blue, at: [-0.24, 0.56]}
  - {id: lb2, name: block, color: red, at: [-0.13, 0.56]}
  - {id: lb3, name: block, color: yellow, at: [-0.02, 0.56]}
  - {id: lb4, name: block, color: green, at: [0.09, 0.56]}
  - {id: lb5, name: block, color: red, at: [0.20, 0.56]}
  - {id: lb6, name: block, color: yellow, at: [-0.24, 0.67]}
  - {id: lb7, name: block, color: green, at: [-0.24, 0.78]}
  - {id: lb8, name: block, color: purple, at: [-0.24, 0.89]}
  - {id: lb9, name: bowl, color: white, at: [0.12, 0.80]}
  - {id: lb10, name: block, color: red, on: lb9}
