surface: ground
objects:
- id: o1
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1754, 0.0575, 0.0352]
  at: [0.0492, 0.8702]
  yaw_deg: 53.8
- id: o2
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1625, 0.0545, 0.0283]
  at: [-0.2752, 0.5652]
  yaw_deg: 79.7
