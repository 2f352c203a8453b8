# A cluttered table (0.4 m high), ten objects.
# Front row (y ~ 0.57), left to right: a yellow banana n1 lying along x, a red apple a1, a yellow
# paper cup u1.
# Middle row (y ~ 0.72): a white plastic bag g1 (left), a pink arch block k1, a blue can c1 (right).
# Back row (y ~ 0.87): a red bucket q1 holding a brown pear (q1a) (left), a transparent jar j1,
# an empty black bowl w1 (right).
surface: table
table_height: 0.4
objects:
  - {id: n1, name: banana, color: yellow, at: [-0.20, 0.57]}
  - {id: a1, name: apple, color: red, at: [0.01, 0.57]}
  - {id: u1, name: cup, color: yellow, material: paper, at: [0.19, 0.58]}
  - {id: g1, name: bag, color: white, material: plastic, at: [-0.23, 0.71]}
  - {id: k1, name: block, color: pink, shape: arch, at: [-0.05, 0.72]}
  - {id: c1, name: can, color: blue, at: [0.12, 0.72]}
  - {id: q1, name: bucket, color: red, at: [-0.20, 0.88]}
  - {id: q1a, name: pear, color: brown, on: q1}
  - {id: j1, name: jar, color: transparent, at: [0.02, 0.87]}
  - {id: w1, name: bowl, color: black, at: [0.20, 0.87]}
