surface: ground
objects:
- id: o1
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1527, 0.042, 0.0285]
  at: [0.0835, 0.8276]
  yaw_deg: 46.8
- id: o2
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.0689, 0.0591, 0.088]
  at: [-0.2011, 0.6762]
  yaw_deg: 74.8
