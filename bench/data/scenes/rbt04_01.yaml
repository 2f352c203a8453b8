surface: ground
objects:
- id: o1
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0513, 0.0513, 0.0933]
  at: [0.2818, 0.6941]
  yaw_deg: 84.0
- id: o2
  name: bucket
  color: silver
  material: plastic
  shape: cylinder
  size: [0.1263, 0.1263, 0.1054]
  at: [-0.0801, 0.6105]
  yaw_deg: -5.5
- id: o3
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0609, 0.0609, 0.0714]
  at: [0.1888, 0.9002]
  yaw_deg: 21.4
- id: o4
  name: bag
  color: pink
  material: fabric
  shape: bag
  size: [0.0963, 0.0508, 0.0961]
  at: [0.098, 0.5014]
  yaw_deg: 84.5
