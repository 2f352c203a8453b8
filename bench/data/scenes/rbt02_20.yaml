surface: ground
objects:
- id: o1
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0469, 0.0469, 0.1194]
  at: [-0.2578, 0.5816]
  yaw_deg: 69.3
- id: o2
  name: mug
  color: blue
  material: ceramic
  shape: cylinder
  size: [0.0772, 0.0618, 0.077]
  at: [-0.0652, 0.5702]
  yaw_deg: 13.9
