# Office things on a table (0.4 m high).
# Front row (y ~ 0.59): a gray metal mug m1 (left), a white ceramic mug m2 (middle), a roll of
# black tape k1 (right).
# Back row (y ~ 0.85): a silver can s1 (left), a blue plastic bottle t1 (middle), and a flat brown
# box (a tray, shape rectangle) x1 on the right holding a yellow foam block (x1a) and a roll of
# white tape (x1b).
surface: table
table_height: 0.4
objects:
  - {id: m1, name: mug, color: gray, material: metal, at: [-0.22, 0.60]}
  - {id: m2, name: mug, color: white, at: [0.00, 0.60]}
  - {id: k1, name: tape, color: black, at: [0.22, 0.58]}
  - {id: s1, name: can, color: silver, at: [-0.21, 0.84]}
  - {id: t1, name: bottle, color: blue, at: [-0.02, 0.86]}
  - {id: x1, name: box, color: brown, shape: rectangle, at: [0.19, 0.83]}
  - {id: x1a, name: block, color: yellow, material: foam, on: x1}
  - {id: x1b, name: tape, color: white, on: x1}
