surface: ground
objects:
- id: o1
  name: block
  color: black
  material: wood
  shape: cuboid
  size: [0.0419, 0.0342, 0.0484]
  at: [0.2697, 0.5378]
  yaw_deg: -30.8
- id: o2
  name: bucket
  color: orange
  material: plastic
  shape: cylinder
  size: [0.1273, 0.1273, 0.1277]
  at: [0.1327, 0.8988]
  yaw_deg: -53.5
- id: o3
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0512, 0.0512, 0.061]
  at: [-0.0593, 0.6608]
  yaw_deg: 3.2
- id: o4
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0624, 0.0624, 0.083]
  at: [0.2115, 0.6548]
  yaw_deg: 55.0
- id: o5
  name: bottle
  color: green
  material: glass
  shape: cylinder
  size: [0.0528, 0.0528, 0.1386]
  at: [-0.2645, 0.5133]
  yaw_deg: -63.7
- id: o6
  name: bowl
  color: blue
  material: wood
  shape: bowl
  size: [0.1794, 0.1794, 0.0468]
  at: [-0.1293, 0.844]
  yaw_deg: 41.0
- id: o7
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0586, 0.0586, 0.1341]
  at: [-0.2082, 0.6565]
  yaw_deg: -51.0
- id: o8
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0592, 0.0592, 0.0639]
  at: [-0.1041, 0.5217]
  yaw_deg: -49.2
- id: o9
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0585, 0.0585, 0.0632]
  at: [0.0302, 0.5248]
  yaw_deg: -15.5
- id: o10
  name: cup
  color: white
  material: paper
  shape: cylinder
  size: [0.0561, 0.0561, 0.0817]
  at: [0.0485, 0.7258]
  yaw_deg: 29.1
