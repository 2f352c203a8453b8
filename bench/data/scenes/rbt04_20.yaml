surface: ground
objects:
- id: o1
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.1052, 0.0611, 0.0799]
  at: [-0.2601, 0.8232]
  yaw_deg: -26.1
- id: o2
  name: bag
  color: blue
  material: plastic
  shape: rectangle
  size: [0.1491, 0.0584, 0.0136]
  at: [0.2831, 0.5925]
  yaw_deg: 39.0
- id: o3
  name: cup
  color: white
  material: plastic
  shape: cylinder
  size: [0.0612, 0.0612, 0.089]
  at: [-0.0179, 0.9142]
  yaw_deg: -23.2
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0624, 0.0624, 0.0545]
  at: [0.0683, 0.7733]
  yaw_deg: 80.4
