# A tower of three on the left (green, red, yellow on top), a tower of two in the middle (blue,
# white cylinder on top), an orange block on its own on the right and a pink cup at the back.
surface: ground
objects:
  - {id: g1, name: block, color: green, at: [-0.18, 0.64]}
  - {id: r1, name: block, color: red, on: g1}
  - {id: y1, name: block, color: yellow, on: r1}
  - {id: b1, name: block, color: blue, at: [0.04, 0.64]}
  - {id: w1, name: block, color: white, shape: cylinder, on: b1}
  - {id: o1, name: block, color: orange, at: [0.24, 0.62]}
  - {id: c1, name: cup, color: pink, material: plastic, at: [0.10, 0.86]}
