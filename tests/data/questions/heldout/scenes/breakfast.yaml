# Breakfast on a table (0.4 m high).
# Back row (y ~ 0.82): a big white ceramic bowl b1 on the left holding a red apple (b1a) and an
# orange (b1b); a brown glass jar j1 in the middle; a transparent glass bottle t1 on the right.
# Front row (y ~ 0.57): a yellow banana n1 lying along x on the left, a blue mug m1 in the middle,
# a yellow plastic cup c1 on the right.
surface: table
table_height: 0.4
objects:
  - {id: b1, name: bowl, color: white, size: [0.18, 0.18, 0.06], at: [-0.18, 0.80]}
  - {id: b1a, name: apple, color: red, size: [0.055, 0.055, 0.05], on: b1}
  - {id: b1b, name: orange, color: orange, on: b1}
  - {id: j1, name: jar, color: brown, at: [0.04, 0.84]}
  - {id: t1, name: bottle, color: transparent, material: glass, at: [0.23, 0.81]}
  - {id: n1, name: banana, color: yellow, at: [-0.17, 0.56]}
  - {id: m1, name: mug, color: blue, at: [0.04, 0.58]}
  - {id: c1, name: cup, color: yellow, material: plastic, at: [0.22, 0.58]}
