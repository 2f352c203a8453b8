surface: ground
objects:
- id: o1
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0569, 0.0569, 0.0953]
  at: [-0.2276, 0.6408]
  yaw_deg: 13.6
- id: o2
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0627, 0.0627, 0.0892]
  at: [-0.0997, 0.6773]
  yaw_deg: -77.2
- id: o3
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0471, 0.0471, 0.1754]
  at: [-0.0862, 0.5034]
  yaw_deg: 16.3
- id: o4
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0667, 0.0667, 0.029]
  at: [0.1636, 0.8899]
  yaw_deg: -8.8
