surface: ground
objects:
- id: o1
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1354, 0.045, 0.0334]
  at: [0.0453, 0.7749]
  yaw_deg: -33.6
- id: o2
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0596, 0.0596, 0.0629]
  at: [-0.0253, 0.6581]
  yaw_deg: -17.9
- id: o3
  name: box
  color: red
  material: plastic
  shape: cuboid
  size: [0.1788, 0.1247, 0.0561]
  at: [0.2945, 0.6997]
  yaw_deg: 34.4
- id: o4
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0336, 0.0486, 0.0374]
  at: [0.2306, 0.8494]
  yaw_deg: -13.0
- id: o5
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.061, 0.061, 0.0748]
  at: [-0.2319, 0.5203]
  yaw_deg: 41.6
- id: o6
  name: bottle
  color: blue
  material: plastic
  shape: cylinder
  size: [0.044, 0.044, 0.1841]
  at: [0.073, 0.8962]
  yaw_deg: -33.1
