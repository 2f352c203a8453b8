surface: ground
objects:
- id: o1
  name: mug
  color: black
  material: metal
  shape: cylinder
  size: [0.0714, 0.0511, 0.0691]
  at: [0.2163, 0.8247]
  yaw_deg: 38.4
- id: o2
  name: bucket
  color: red
  material: metal
  shape: cylinder
  size: [0.1542, 0.1542, 0.1348]
  at: [-0.2601, 0.6906]
  yaw_deg: 11.8
- id: o3
  name: cup
  color: red
  material: plastic
  shape: cylinder
  size: [0.059, 0.059, 0.0857]
  at: [0.0361, 0.5787]
  yaw_deg: 55.1
- id: o4
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1516, 0.0549, 0.0322]
  at: [0.0732, 0.7201]
  yaw_deg: -20.2
