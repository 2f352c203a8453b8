surface: ground
objects:
- id: o1
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0319, 0.0509, 0.0391]
  at: [-0.1087, 0.7102]
  yaw_deg: -64.6
- id: o2
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0319, 0.0509, 0.0783]
  'on': o1
  yaw_deg: -64.6
- id: o3
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0319, 0.0426, 0.0473]
  'on': o2
  yaw_deg: -64.6
- id: o4
  name: bowl
  color: white
  material: metal
  shape: bowl
  size: [0.1273, 0.1273, 0.0712]
  at: [0.2347, 0.8857]
  yaw_deg: 70.7
- id: o5
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0583, 0.0583, 0.0463]
  'on': o4
  yaw_deg: 70.7
- id: o6
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.1338, 0.052, 0.0999]
  at: [-0.1973, 0.7962]
  yaw_deg: -39.7
- id: o7
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0578, 0.0578, 0.0691]
  at: [-0.1383, 0.838]
  yaw_deg: 55.4
- id: o8
  name: block
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.059, 0.059, 0.0593]
  at: [0.0622, 0.5108]
  yaw_deg: -50.7
- id: o9
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0515, 0.0515, 0.0898]
  at: [-0.1991, 0.7079]
  yaw_deg: 20.9
- id: o10
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1526, 0.0498, 0.0282]
  at: [0.0902, 0.6694]
  yaw_deg: -70.5
- id: o11
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.0956, 0.0593, 0.0787]
  at: [-0.0493, 0.8596]
  yaw_deg: 88.7
- id: o12
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.182, 0.042, 0.0337]
  at: [0.2983, 0.758]
  yaw_deg: 50.7
