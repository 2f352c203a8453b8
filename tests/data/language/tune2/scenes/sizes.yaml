# Big and small copies of the same colour. Front row: big red, small red, small blue, big blue
# block. Middle row: big, medium and small green block, a tall yellow block and a flat yellow
# block. Back: a big and a small white cup.
surface: ground
objects:
  - {id: sz1, name: block, color: red, size: [0.065, 0.065, 0.065], at: [-0.22, 0.57]}
  - {id: sz2, name: block, color: red, size: [0.03, 0.03, 0.03], at: [-0.10, 0.57]}
  - {id: sz3, name: block, color: blue, size: [0.03, 0.03, 0.03], at: [0.02, 0.57]}
  - {id: sz4, name: block, color: blue, size: [0.065, 0.065, 0.065], at: [0.14, 0.57]}
  - {id: sz5, name: block, color: green, size: [0.065, 0.065, 0.065], at: [-0.24, 0.72]}
  - {id: sz6, name: block, color: green, size: [0.05, 0.05, 0.05], at: [-0.12, 0.72]}
  - {id: sz7, name: block, color: green, size: [0.03, 0.03, 0.03], at: [-0.01, 0.72]}
  - {id: sz8, name: block, color: yellow, size: [0.05, 0.05, 0.08], at: [0.11, 0.72]}
  - {id: sz9, name: block, color: yellow, size: [0.05, 0.05, 0.025], at: [0.23, 0.72]}
  - {id: sz10, name: cup, color: white, size: [0.065, 0.065, 0.10], at: [-0.15, 0.87]}
  - {id: sz11, name: cup, color: white, size: [0.05, 0.05, 0.06], at: [0.00, 0.87]}
