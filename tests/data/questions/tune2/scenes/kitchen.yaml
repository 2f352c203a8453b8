# A kitchen counter (table, 0.4 m high) with drinkware, no containers.
# Front row (y ~ 0.59), left to right: a big white ceramic mug m1, a small black mug m2, a blue
# plastic cup c1, a transparent glass cup c2.
# Back row (y ~ 0.84), left to right: a tall green glass bottle t1, a short transparent plastic
# bottle t2, a brown glass jar j1, a red can n1.
surface: table
table_height: 0.4
objects:
  - {id: m1, name: mug, color: white, size: [0.085, 0.062, 0.09], at: [-0.22, 0.60]}
  - {id: m2, name: mug, color: black, size: [0.068, 0.05, 0.065], at: [-0.07, 0.58]}
  - {id: c1, name: cup, color: blue, material: plastic, at: [0.08, 0.60]}
  - {id: c2, name: cup, color: transparent, material: glass, at: [0.23, 0.58]}
  - {id: t1, name: bottle, color: green, material: glass, size: [0.06, 0.06, 0.19], at: [-0.21, 0.84]}
  - {id: t2, name: bottle, color: transparent, size: [0.045, 0.045, 0.11], at: [-0.05, 0.85]}
  - {id: j1, name: jar, color: brown, at: [0.10, 0.83]}
  - {id: n1, name: can, color: red, at: [0.25, 0.85]}
