surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0312, 0.0613, 0.053]
  at: [0.1212, 0.6527]
  yaw_deg: -24.7
- id: o2
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0312, 0.0514, 0.0703]
  'on': o1
  yaw_deg: -24.7
- id: o3
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0312, 0.0514, 0.0738]
  'on': o2
  yaw_deg: -24.7
- id: o4
  name: bowl
  color: black
  material: metal
  shape: bowl
  size: [0.1481, 0.1481, 0.0767]
  at: [-0.0703, 0.7173]
  yaw_deg: 50.7
- id: o5
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0605, 0.0605, 0.0604]
  'on': o4
  yaw_deg: 50.7
- id: o6
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0634, 0.0634, 0.0967]
  at: [-0.2531, 0.5134]
  yaw_deg: 72.7
- id: o7
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0517, 0.0517, 0.0806]
  at: [-0.1749, 0.5254]
  yaw_deg: -11.5
- id: o8
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.1213, 0.0578, 0.0737]
  at: [0.0108, 0.5112]
  yaw_deg: -30.9
- id: o9
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0478, 0.0478, 0.1824]
  at: [-0.2064, 0.7887]
  yaw_deg: 36.1
- id: o10
  name: mug
  color: white
  material: metal
  shape: cylinder
  size: [0.0724, 0.0564, 0.0812]
  at: [0.1958, 0.84]
  yaw_deg: 62.5
- id: o11
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0656, 0.0656, 0.0555]
  at: [0.0545, 0.8114]
  yaw_deg: -87.8
- id: o12
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0611, 0.0611, 0.0468]
  at: [0.0845, 0.892]
  yaw_deg: 16.5
