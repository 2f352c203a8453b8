# Six different things on a diagonal line from front-left to back-right (about 10-11 cm right and 7-8 cm
# back per step), and two things off the line: a yellow block front-right, a pink cup back-left.
surface: ground
objects:
  - {id: dc1, name: block, color: red, at: [-0.25, 0.53]}
  - {id: dc2, name: cup, color: blue, at: [-0.14, 0.61]}
  - {id: dc3, name: apple, color: red, at: [-0.04, 0.68]}
  - {id: dc4, name: can, color: silver, at: [0.06, 0.75]}
  - {id: dc5, name: mug, color: white, at: [0.17, 0.83]}
  - {id: dc6, name: bottle, color: green, at: [0.29, 0.915]}
  - {id: dc7, name: block, color: yellow, at: [0.18, 0.58]}
  - {id: dc8, name: cup, color: pink, at: [-0.20, 0.85]}
