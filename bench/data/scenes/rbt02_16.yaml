surface: ground
objects:
- id: o1
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0651, 0.0651, 0.0703]
  at: [0.2435, 0.8055]
  yaw_deg: 27.3
- id: o2
  name: cup
  color: pink
  material: paper
  shape: cylinder
  size: [0.0579, 0.0579, 0.0899]
  at: [-0.1816, 0.5504]
  yaw_deg: 75.5
