# Lunch on a table (0.4 m high).
# Back left: a big green plastic bowl w1 holding a red apple (w1a) and a yellow pear (w1b).
# Back middle: a transparent plastic bottle t1.  Back right: a brown box x1 holding an orange (x1a).
# Front row (y ~ 0.59), left to right: a white cup c1, a red metal mug m1, a silver can n1.
surface: table
table_height: 0.4
objects:
  - {id: w1, name: bowl, color: green, material: plastic, size: [0.18, 0.18, 0.06], at: [-0.18, 0.80]}
  - {id: w1a, name: apple, color: red, size: [0.055, 0.055, 0.05], on: w1}
  - {id: w1b, name: pear, color: yellow, on: w1}
  - {id: t1, name: bottle, color: transparent, at: [0.00, 0.84]}
  - {id: x1, name: box, color: brown, at: [0.17, 0.82]}
  - {id: x1a, name: orange, color: orange, on: x1}
  - {id: c1, name: cup, color: white, at: [-0.20, 0.58]}
  - {id: m1, name: mug, color: red, material: metal, at: [0.00, 0.60]}
  - {id: n1, name: can, color: silver, at: [0.20, 0.58]}
