surface: ground
objects:
- id: o1
  name: bucket
  color: silver
  material: metal
  shape: cylinder
  size: [0.1624, 0.1624, 0.1064]
  at: [0.0701, 0.5847]
  yaw_deg: 22.1
- id: o2
  name: bucket
  color: orange
  material: metal
  shape: cylinder
  size: [0.152, 0.152, 0.1336]
  at: [-0.1319, 0.8971]
  yaw_deg: -53.2
