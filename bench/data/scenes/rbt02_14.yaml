surface: ground
objects:
- id: o1
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0507, 0.0507, 0.0895]
  at: [0.101, 0.9082]
  yaw_deg: 42.3
- id: o2
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.0918, 0.0494, 0.0676]
  at: [0.1462, 0.5103]
  yaw_deg: -32.7
