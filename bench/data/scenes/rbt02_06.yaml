surface: ground
objects:
- id: o1
  name: bucket
  color: yellow
  material: metal
  shape: cylinder
  size: [0.1768, 0.1768, 0.1277]
  at: [-0.0429, 0.7278]
  yaw_deg: -3.4
- id: o2
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0514, 0.0514, 0.0286]
  at: [-0.2537, 0.6751]
  yaw_deg: 47.8
