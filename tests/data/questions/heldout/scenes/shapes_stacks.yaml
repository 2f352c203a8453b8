# Blocks of different shapes on the floor, some stacked.
# Front left (-0.20, 0.60): stack of three -- blue cuboid s1 (bottom), red cylinder s2, green
# triangular s3 (top).
# Front middle: a yellow arch a1 on its own.
# Front right (0.20, 0.60): a white flat rectangle block p1 with a black cube p2 on it.
# Back row: a purple circular (disc) block d1 (left), a big orange cube g1 (6.5 cm, middle), a
# tiny pink cube k1 (3 cm), and a white plastic cup c1 at the back right.
surface: ground
objects:
  - {id: s1, name: block, color: blue, at: [-0.20, 0.60]}
  - {id: s2, name: block, color: red, shape: cylinder, on: s1}
  - {id: s3, name: block, color: green, shape: triangular, on: s2}
  - {id: a1, name: block, color: yellow, shape: arch, at: [0.00, 0.60]}
  - {id: p1, name: block, color: white, shape: rectangle, at: [0.20, 0.60]}
  - {id: p2, name: block, color: black, on: p1}
  - {id: d1, name: block, color: purple, shape: circular, at: [-0.16, 0.84]}
  - {id: g1, name: block, color: orange, size: [0.065, 0.065, 0.065], at: [0.02, 0.85]}
  - {id: k1, name: block, color: pink, size: [0.03, 0.03, 0.03], at: [0.14, 0.84]}
  - {id: c1, name: cup, color: white, material: plastic, at: [0.25, 0.86]}
