surface: ground
objects:
- id: o1
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.2085, 0.1043, 0.0529]
  at: [-0.144, 0.5322]
  yaw_deg: -66.9
- id: o2
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0589, 0.0589, 0.0257]
  at: [0.2103, 0.5327]
  yaw_deg: 76.2
- id: o3
  name: bucket
  color: orange
  material: metal
  shape: cylinder
  size: [0.1497, 0.1497, 0.1226]
  at: [0.0169, 0.7632]
  yaw_deg: 18.9
- id: o4
  name: bottle
  color: light blue
  material: plastic
  shape: cylinder
  size: [0.0611, 0.0611, 0.1519]
  at: [0.2213, 0.911]
  yaw_deg: 78.5
- id: o5
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0598, 0.0598, 0.1872]
  at: [-0.1064, 0.9023]
  yaw_deg: 46.8
- id: o6
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0568, 0.0568, 0.0524]
  at: [-0.2395, 0.7815]
  yaw_deg: -72.2
