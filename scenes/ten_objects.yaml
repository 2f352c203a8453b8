# Ten catalogue objects of different names, colors, shapes and materials on the floor.
surface: ground
objects:
  - {id: o1, name: block, color: red, at: [-0.25, 0.56]}
  - {id: o2, name: can, color: silver, at: [-0.12, 0.58]}
  - {id: o3, name: banana, color: yellow, yaw_deg: 20, at: [0.03, 0.56]}
  - {id: o4, name: mug, color: blue, at: [0.18, 0.58]}
  - {id: o5, name: orange, color: orange, at: [0.27, 0.70]}
  - {id: o6, name: bottle, color: transparent, material: glass, at: [-0.26, 0.72]}
  - {id: o7, name: tape, color: white, at: [-0.11, 0.72]}
  - {id: o8, name: block, color: green, shape: triangular, material: plastic, at: [0.06, 0.71]}
  - {id: o9, name: bowl, color: white, at: [-0.16, 0.86]}
  - {id: o10, name: box, color: brown, at: [0.14, 0.86]}
