surface: ground
objects:
- id: o1
  name: block
  color: green
  material: plastic
  shape: cuboid
  size: [0.042, 0.0641, 0.0529]
  at: [-0.0352, 0.5308]
  yaw_deg: 52.1
- id: o2
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.0418, 0.052, 0.0791]
  'on': o1
  yaw_deg: 52.1
- id: o3
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0418, 0.052, 0.0604]
  'on': o2
  yaw_deg: 52.1
- id: o4
  name: block
  color: blue
  material: plastic
  shape: cuboid
  size: [0.0605, 0.0637, 0.0545]
  at: [-0.0473, 0.6607]
  yaw_deg: -2.6
- id: o5
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.032, 0.0326, 0.0371]
  'on': o4
  yaw_deg: -2.6
- id: o6
  name: block
  color: blue
  material: wood
  shape: cuboid
  size: [0.032, 0.0326, 0.0258]
  'on': o5
  yaw_deg: -2.6
- id: o7
  name: bowl
  color: green
  material: metal
  shape: bowl
  size: [0.1663, 0.1663, 0.0511]
  at: [0.2034, 0.765]
  yaw_deg: 39.0
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0628, 0.0628, 0.0569]
  'on': o7
  yaw_deg: 39.0
- id: o9
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0377, 0.0344, 0.0727]
  'on': o7
  yaw_deg: 39.0
- id: o10
  name: bowl
  color: white
  material: plastic
  shape: bowl
  size: [0.1571, 0.1571, 0.0512]
  at: [-0.0441, 0.9137]
  yaw_deg: -50.4
- id: o11
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.052, 0.0608, 0.0349]
  'on': o10
  yaw_deg: -50.4
- id: o12
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0585, 0.0585, 0.049]
  at: [0.0454, 0.7186]
  yaw_deg: 84.6
- id: o13
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0506, 0.0506, 0.0691]
  at: [-0.1556, 0.6508]
  yaw_deg: 61.7
- id: o14
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0551, 0.0551, 0.1051]
  at: [0.2696, 0.525]
  yaw_deg: 34.9
- id: o15
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0573, 0.0573, 0.0748]
  at: [0.0971, 0.5644]
  yaw_deg: 32.0
- id: o16
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0457, 0.0457, 0.143]
  at: [0.1067, 0.6636]
  yaw_deg: -44.0
