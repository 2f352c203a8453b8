surface: ground
objects:
- id: o1
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0672, 0.0672, 0.0246]
  at: [-0.0396, 0.5907]
  yaw_deg: -33.8
- id: o2
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.2148, 0.1569, 0.0688]
  at: [-0.0204, 0.8914]
  yaw_deg: 49.5
- id: o3
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1791, 0.0432, 0.0332]
  at: [0.2395, 0.8051]
  yaw_deg: 87.0
- id: o4
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0394, 0.0453, 0.0296]
  at: [0.1112, 0.7025]
  yaw_deg: -4.4
