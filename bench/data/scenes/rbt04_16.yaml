surface: ground
objects:
- id: o1
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.065, 0.065, 0.0629]
  at: [-0.1241, 0.9136]
  yaw_deg: -12.0
- id: o2
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0587, 0.0587, 0.0628]
  at: [-0.2305, 0.8258]
  yaw_deg: 32.5
- id: o3
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.053, 0.053, 0.0667]
  at: [-0.1143, 0.5081]
  yaw_deg: 73.2
- id: o4
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1615, 0.0478, 0.0311]
  at: [0.1392, 0.7349]
  yaw_deg: 2.6
