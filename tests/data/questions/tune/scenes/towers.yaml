# Block towers on the floor.
# Front left (-0.18, 0.62): tower of three -- green g1 (bottom), red r1, yellow y1 (top).
# Front middle (0.04, 0.62): tower of two -- blue b1 (bottom), white cylinder e1 (top).
# Front right: a black triangular block k1 on its own.
# Back row: an orange cylinder block o1 (left), a big purple cube p1 (6.5 cm, middle), a pink
# plastic cup u1 (right).
surface: ground
objects:
  - {id: g1, name: block, color: green, at: [-0.18, 0.62]}
  - {id: r1, name: block, color: red, on: g1}
  - {id: y1, name: block, color: yellow, on: r1}
  - {id: b1, name: block, color: blue, at: [0.04, 0.62]}
  - {id: e1, name: block, color: white, shape: cylinder, on: b1}
  - {id: k1, name: block, color: black, shape: triangular, at: [0.24, 0.60]}
  - {id: o1, name: block, color: orange, shape: cylinder, at: [-0.12, 0.85]}
  - {id: p1, name: block, color: purple, size: [0.065, 0.065, 0.065], at: [0.06, 0.86]}
  - {id: u1, name: cup, color: pink, material: plastic, at: [0.24, 0.86]}
