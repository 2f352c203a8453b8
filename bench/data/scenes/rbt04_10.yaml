surface: ground
objects:
- id: o1
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0534, 0.0534, 0.0153]
  at: [-0.1642, 0.6082]
  yaw_deg: 72.1
- id: o2
  name: box
  color: white
  material: wood
  shape: cuboid
  size: [0.2139, 0.1736, 0.0928]
  at: [0.1428, 0.7618]
  yaw_deg: -35.5
- id: o3
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0345, 0.0425, 0.0272]
  at: [-0.1928, 0.8182]
  yaw_deg: 9.2
- id: o4
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0521, 0.0521, 0.0196]
  at: [-0.0859, 0.8282]
  yaw_deg: 70.3
