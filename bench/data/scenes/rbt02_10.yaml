surface: ground
objects:
- id: o1
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0668, 0.0668, 0.0185]
  at: [0.1463, 0.7523]
  yaw_deg: 16.2
- id: o2
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1309, 0.0428, 0.0325]
  at: [-0.0534, 0.8084]
  yaw_deg: -68.6
