surface: ground
objects:
- id: o1
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0507, 0.0573, 0.0546]
  at: [0.1605, 0.589]
  yaw_deg: 44.3
- id: o2
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0578, 0.0578, 0.0591]
  at: [0.0428, 0.5016]
  yaw_deg: 52.5
