# New setup: other colours, three of one colour, default-size boxes in other places.
surface: ground
objects:
  - {id: p1, name: block, color: purple, at: [-0.26, 0.56]}
  - {id: o1, name: block, color: orange, at: [-0.13, 0.60]}
  - {id: p2, name: block, color: purple, at: [0.0, 0.56]}
  - {id: o2, name: block, color: orange, at: [0.13, 0.62]}
  - {id: p3, name: block, color: purple, at: [0.26, 0.57]}
  - {id: bb, name: box, color: blue, at: [-0.13, 0.83]}
  - {id: wb, name: box, color: red, at: [0.17, 0.83]}
