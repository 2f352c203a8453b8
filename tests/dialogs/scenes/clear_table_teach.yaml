# Teach "clear the table" on a 0.4 m table: a red block and a red apple go into the brown box.
surface: table
table_height: 0.4
objects:
  - {id: r1, name: block, color: red, at: [-0.20, 0.58]}
  - {id: a1, name: apple, color: red, at: [0.02, 0.58]}
  - {id: bx, name: box, color: brown, at: [0.14, 0.82]}
