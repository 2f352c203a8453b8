# Objects on a table (surface: table, 40 cm high).
# t1 blue box (0.15, 0.80) holding t2 green block.  t3 green block standing on the table
# (-0.15, 0.60).  t4 red block (-0.20, 0.82) with t5 yellow block stacked on it.
# t6 white mug (0.00, 0.62), t7 black mug (0.20, 0.58), t8 transparent glass bottle
# (-0.02, 0.85).
surface: table
table_height: 0.4
objects:
  - {id: t1, name: box, color: blue, material: plastic, at: [0.15, 0.80]}
  - {id: t2, name: block, color: green, on: t1}
  - {id: t3, name: block, color: green, at: [-0.15, 0.60]}
  - {id: t4, name: block, color: red, at: [-0.20, 0.82]}
  - {id: t5, name: block, color: yellow, on: t4}
  - {id: t6, name: mug, color: white, at: [0.00, 0.62]}
  - {id: t7, name: mug, color: black, at: [0.20, 0.58]}
  - {id: t8, name: bottle, color: transparent, material: glass, at: [-0.02, 0.85]}
