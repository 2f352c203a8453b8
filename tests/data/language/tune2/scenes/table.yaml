# On a table: a brown box (back left) holding a green block and a red apple, a red block with a
# white block on top (back middle-right), a silver can at the far back right, a yellow cup and a blue
# mug at the front, and a black bowl holding an orange at the front right.
surface: table
table_height: 0.4
objects:
  - {id: tt1, name: box, color: brown, at: [-0.17, 0.81]}
  - {id: tt2, name: block, color: green, on: tt1}
  - {id: tt3, name: apple, color: red, on: tt1}
  - {id: tt4, name: block, color: red, at: [0.10, 0.80]}
  - {id: tt5, name: block, color: white, on: tt4}
  - {id: tt6, name: mug, color: blue, at: [-0.02, 0.58]}
  - {id: tt7, name: cup, color: yellow, at: [-0.21, 0.58]}
  - {id: tt8, name: bowl, color: black, at: [0.19, 0.60]}
  - {id: tt9, name: orange, color: orange, on: tt8}
  - {id: tt10, name: can, color: silver, at: [0.25, 0.90]}
