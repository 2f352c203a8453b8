surface: ground
objects:
- id: o1
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0632, 0.0632, 0.0762]
  at: [0.2976, 0.7027]
  yaw_deg: -3.4
- id: o2
  name: bucket
  color: green
  material: plastic
  shape: cylinder
  size: [0.1555, 0.1555, 0.1442]
  at: [-0.1728, 0.6395]
  yaw_deg: 80.1
