# A cluttered floor: twelve things, nearly all different, in three loose rows; a blue bowl holds
# a red apple and a green apple stands loose.
surface: ground
objects:
  - {id: cl1, name: block, color: red, at: [-0.25, 0.55]}
  - {id: cl2, name: banana, color: yellow, at: [-0.08, 0.55]}
  - {id: cl3, name: mug, color: blue, at: [0.10, 0.56]}
  - {id: cl4, name: can, color: silver, at: [0.25, 0.55]}
  - {id: cl5, name: apple, color: green, at: [-0.24, 0.71]}
  - {id: cl6, name: cup, color: white, at: [-0.09, 0.70]}
  - {id: cl7, name: orange, color: orange, at: [0.07, 0.71]}
  - {id: cl8, name: bottle, color: transparent, material: glass, at: [0.24, 0.71]}
  - {id: cl9, name: tape, color: black, at: [-0.22, 0.87]}
  - {id: cl10, name: bowl, color: blue, at: [-0.02, 0.86]}
  - {id: cl11, name: apple, color: red, on: cl10}
  - {id: cl12, name: bag, color: pink, at: [0.20, 0.87]}
