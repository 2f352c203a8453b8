surface: ground
objects:
- id: o1
  name: bucket
  color: green
  material: plastic
  shape: cylinder
  size: [0.1655, 0.1655, 0.0959]
  at: [0.2253, 0.78]
  yaw_deg: 87.4
- id: o2
  name: mug
  color: white
  material: plastic
  shape: cylinder
  size: [0.0793, 0.0535, 0.0854]
  at: [0.0231, 0.5348]
  yaw_deg: -55.6
