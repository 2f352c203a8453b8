surface: ground
objects:
- id: o1
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0303, 0.0463, 0.0772]
  at: [0.2631, 0.7787]
  yaw_deg: -54.3
- id: o2
  name: bottle
  color: green
  material: glass
  shape: cylinder
  size: [0.0507, 0.0507, 0.1147]
  at: [0.0942, 0.5144]
  yaw_deg: -23.9
