# Table-top kitchen scene (table 0.4 m high).
# Front row (y = 0.58): white mug m1 on the left, red cup m2 in the middle, white mug m3 on the
# right -- the two mugs look alike.
# Back (y ~ 0.80): big blue bowl q1 on the left holding a green apple (q1a) and an orange (q1b);
# a brown jar j1 in the middle; a gray bucket q2 on the right holding a red can (q2a).
surface: table
table_height: 0.4
objects:
  - {id: m1, name: mug, color: white, at: [-0.24, 0.58]}
  - {id: m2, name: cup, color: red, at: [0.00, 0.58]}
  - {id: m3, name: mug, color: white, at: [0.22, 0.58]}
  - {id: q1, name: bowl, color: blue, size: [0.18, 0.18, 0.07], at: [-0.19, 0.80]}
  - {id: q1a, name: apple, color: green, size: [0.055, 0.055, 0.05], on: q1}
  - {id: q1b, name: orange, color: orange, on: q1}
  - {id: j1, name: jar, color: brown, at: [0.00, 0.84]}
  - {id: q2, name: bucket, color: gray, at: [0.18, 0.80]}
  - {id: q2a, name: can, color: red, on: q2}
