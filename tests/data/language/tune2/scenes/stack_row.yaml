# A stack of three at the back left (green bottom, red middle, blue top), a stack of two at the
# back right (yellow bottom, green top), a white cup between the stacks, and a front row of four
# loose blocks (red, blue, yellow, green from left to right).
surface: ground
objects:
  - {id: sr1, name: block, color: green, at: [-0.20, 0.78]}
  - {id: sr2, name: block, color: red, on: sr1}
  - {id: sr3, name: block, color: blue, on: sr2}
  - {id: sr4, name: block, color: yellow, at: [0.20, 0.78]}
  - {id: sr5, name: block, color: green, on: sr4}
  - {id: sr6, name: cup, color: white, at: [0.00, 0.82]}
  - {id: sr7, name: block, color: red, at: [-0.165, 0.57]}
  - {id: sr8, name: block, color: blue, at: [-0.055, 0.57]}
  - {id: sr9, name: block, color: yellow, at: [0.055, 0.57]}
  - {id: sr10, name: block, color: green, at: [0.165, 0.57]}
