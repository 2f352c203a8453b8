# Two buckets and a bowl on the floor.
# Front left: orange plastic bucket q1 (17 cm wide, the bigger bucket) holding a blue block (q1a) and a red can (q1b).
# Front right: silver metal bucket q2 holding a green apple (q2a).
# Between the buckets, at the front: a yellow block y1.
# Back middle: a pink plastic bowl w1, empty.
# Back left: a red apple r1 on the floor.  Back right: a green block g1.
surface: ground
objects:
  - {id: q1, name: bucket, color: orange, size: [0.17, 0.17, 0.11], at: [-0.18, 0.62]}
  - {id: q1a, name: block, color: blue, on: q1}
  - {id: q1b, name: can, color: red, on: q1}
  - {id: q2, name: bucket, color: silver, material: metal, at: [0.18, 0.62]}
  - {id: q2a, name: apple, color: green, on: q2}
  - {id: y1, name: block, color: yellow, at: [0.00, 0.60]}
  - {id: w1, name: bowl, color: pink, material: plastic, at: [0.00, 0.84]}
  - {id: r1, name: apple, color: red, at: [-0.28, 0.86]}
  - {id: g1, name: block, color: green, at: [0.28, 0.86]}
