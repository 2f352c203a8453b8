# A cluttered table (0.4 m high), ten objects in three loose rows.
# Front (y ~ 0.55): blue fabric bag o1, silver tape o2, red mug o3, green can o4 (left to right).
# Middle (y ~ 0.73): white plastic jar o5 (left), yellow block o6, black metal bowl o7 (right)
# holding a blue block (o7a).
# Back (y ~ 0.88): light blue bottle o8 (left), pink cup o9 (middle), orange o10 (right).
surface: table
table_height: 0.4
objects:
  - {id: o1, name: bag, color: blue, at: [-0.22, 0.55]}
  - {id: o2, name: tape, color: silver, at: [-0.06, 0.55]}
  - {id: o3, name: mug, color: red, at: [0.10, 0.55]}
  - {id: o4, name: can, color: green, at: [0.24, 0.55]}
  - {id: o5, name: jar, color: white, material: plastic, at: [-0.24, 0.74]}
  - {id: o6, name: block, color: yellow, at: [-0.08, 0.73]}
  - {id: o7, name: bowl, color: black, material: metal, at: [0.14, 0.73]}
  - {id: o7a, name: block, color: blue, on: o7}
  - {id: o8, name: bottle, color: light blue, at: [-0.20, 0.88]}
  - {id: o9, name: cup, color: pink, at: [-0.02, 0.89]}
  - {id: o10, name: orange, color: orange, at: [0.22, 0.89]}
