# Three groups of three: a left group of blocks (red, blue in front, yellow behind), a right
# group (red and green block in front, blue cup behind) and a back line (red apple, yellow block,
# green pear).
surface: ground
objects:
  - {id: tg1, name: block, color: red, at: [-0.25, 0.56]}
  - {id: tg2, name: block, color: blue, at: [-0.14, 0.56]}
  - {id: tg3, name: block, color: yellow, at: [-0.195, 0.67]}
  - {id: tg4, name: block, color: red, at: [0.14, 0.56]}
  - {id: tg5, name: block, color: green, at: [0.25, 0.56]}
  - {id: tg6, name: cup, color: blue, at: [0.195, 0.67]}
  - {id: tg7, name: apple, color: red, at: [-0.12, 0.87]}
  - {id: tg8, name: block, color: yellow, at: [0.00, 0.87]}
  - {id: tg9, name: pear, color: green, at: [0.12, 0.87]}
