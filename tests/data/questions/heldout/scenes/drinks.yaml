# Drinks on a table (0.4 m high).
# Back row (y ~ 0.83), left to right: a tall green glass bottle t1 (19 cm), a short white plastic
# bottle t2 (11 cm), a red can n1, a blue can n2.
# Front row (y = 0.58): a transparent glass cup c1 (left), a pink paper cup c2 (middle), a black
# ceramic mug m1 (right).
surface: table
table_height: 0.4
objects:
  - {id: t1, name: bottle, color: green, material: glass, size: [0.06, 0.06, 0.19], at: [-0.23, 0.82]}
  - {id: t2, name: bottle, color: white, material: plastic, size: [0.045, 0.045, 0.11], at: [-0.08, 0.84]}
  - {id: n1, name: can, color: red, at: [0.08, 0.84]}
  - {id: n2, name: can, color: blue, at: [0.23, 0.82]}
  - {id: c1, name: cup, color: transparent, material: glass, at: [-0.20, 0.58]}
  - {id: c2, name: cup, color: pink, material: paper, at: [0.00, 0.58]}
  - {id: m1, name: mug, color: black, at: [0.20, 0.58]}
