# Mixed things on a table (0.4 m high).
# Front row (y ~ 0.57), left to right: a white jar j1, a yellow banana n1 lying along x, a blue
# cube k1, a green glass bottle t1.
# Back row (y ~ 0.85): a red cube k2 (left), a roll of brown tape a1, a gray metal bucket q1 (right)
# holding a green apple (q1a).
surface: table
table_height: 0.4
objects:
  - {id: j1, name: jar, color: white, material: plastic, at: [-0.25, 0.57]}
  - {id: n1, name: banana, color: yellow, at: [-0.07, 0.56]}
  - {id: k1, name: block, color: blue, at: [0.10, 0.58]}
  - {id: t1, name: bottle, color: green, material: glass, at: [0.24, 0.58]}
  - {id: k2, name: block, color: red, at: [-0.20, 0.85]}
  - {id: a1, name: tape, color: brown, at: [-0.03, 0.86]}
  - {id: q1, name: bucket, color: gray, material: metal, at: [0.16, 0.83]}
  - {id: q1a, name: apple, color: green, on: q1}
