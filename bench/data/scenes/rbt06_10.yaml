surface: ground
objects:
- id: o1
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0542, 0.0542, 0.0623]
  at: [0.2424, 0.7149]
  yaw_deg: 88.2
- id: o2
  name: mug
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0698, 0.0552, 0.0656]
  at: [-0.2941, 0.5549]
  yaw_deg: -73.8
- id: o3
  name: bucket
  color: silver
  material: plastic
  shape: cylinder
  size: [0.1743, 0.1743, 0.0958]
  at: [-0.0911, 0.8119]
  yaw_deg: -12.9
- id: o4
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0542, 0.0542, 0.0821]
  at: [-0.1554, 0.5962]
  yaw_deg: 83.6
- id: o5
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0632, 0.0632, 0.05]
  at: [0.2374, 0.5127]
  yaw_deg: -75.8
- id: o6
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0454, 0.0468, 0.0767]
  at: [0.1333, 0.8582]
  yaw_deg: 79.4
