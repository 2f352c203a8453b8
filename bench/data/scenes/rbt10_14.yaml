surface: ground
objects:
- id: o1
  name: mug
  color: red
  material: metal
  shape: cylinder
  size: [0.0834, 0.056, 0.0765]
  at: [0.1674, 0.578]
  yaw_deg: 22.8
- id: o2
  name: bucket
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.1554, 0.1554, 0.1026]
  at: [-0.2439, 0.5502]
  yaw_deg: -35.2
- id: o3
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.174, 0.0586, 0.0354]
  at: [0.1156, 0.8849]
  yaw_deg: -17.4
- id: o4
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0624, 0.0624, 0.025]
  at: [0.0295, 0.7836]
  yaw_deg: 13.6
- id: o5
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0531, 0.0644, 0.0465]
  at: [-0.0107, 0.5224]
  yaw_deg: 53.8
- id: o6
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0568, 0.0568, 0.0253]
  at: [-0.1451, 0.7902]
  yaw_deg: -9.9
- id: o7
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0573, 0.0573, 0.1153]
  at: [0.2089, 0.7431]
  yaw_deg: 46.9
- id: o8
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0628, 0.0628, 0.0186]
  at: [-0.2708, 0.727]
  yaw_deg: -23.5
- id: o9
  name: mug
  color: blue
  material: ceramic
  shape: cylinder
  size: [0.0787, 0.0501, 0.069]
  at: [-0.221, 0.9036]
  yaw_deg: 6.8
- id: o10
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.054, 0.054, 0.0861]
  at: [-0.0938, 0.65]
  yaw_deg: 24.4
