surface: ground
objects:
- id: o1
  name: bag
  color: red
  material: paper
  shape: bag
  size: [0.089, 0.0455, 0.1031]
  at: [0.1249, 0.6573]
  yaw_deg: 1.1
- id: o2
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0584, 0.0584, 0.0923]
  at: [0.0121, 0.8357]
  yaw_deg: -43.9
