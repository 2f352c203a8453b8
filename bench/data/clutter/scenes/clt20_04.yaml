surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0584, 0.0598, 0.0647]
  at: [0.1292, 0.5172]
  yaw_deg: 65.4
- id: o2
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0584, 0.058, 0.0301]
  'on': o1
  yaw_deg: 65.4
- id: o3
  name: box
  color: white
  material: plastic
  shape: rectangle
  size: [0.1496, 0.128, 0.0276]
  at: [0.2277, 0.5831]
  yaw_deg: -64.0
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0611, 0.0611, 0.054]
  'on': o3
  yaw_deg: -64.0
- id: o5
  name: box
  color: brown
  material: wood
  shape: cuboid
  size: [0.2056, 0.1725, 0.0529]
  at: [-0.1033, 0.6904]
  yaw_deg: -53.6
- id: o6
  name: block
  color: blue
  material: wood
  shape: circular
  size: [0.0636, 0.0636, 0.0223]
  'on': o5
  yaw_deg: -53.6
- id: o7
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.051, 0.051, 0.0981]
  at: [0.0619, 0.696]
  yaw_deg: -0.1
- id: o8
  name: block
  color: brown
  material: plastic
  shape: cuboid
  size: [0.0359, 0.0536, 0.0384]
  at: [-0.2127, 0.9045]
  yaw_deg: -1.8
- id: o9
  name: bottle
  color: light blue
  material: plastic
  shape: cylinder
  size: [0.0498, 0.0498, 0.1151]
  at: [-0.2922, 0.5471]
  yaw_deg: -27.2
- id: o10
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.149, 0.0537, 0.0317]
  at: [-0.0256, 0.8871]
  yaw_deg: -85.0
- id: o11
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0561, 0.0561, 0.0294]
  at: [0.0454, 0.7777]
  yaw_deg: 30.2
- id: o12
  name: bag
  color: pink
  material: fabric
  shape: rectangle
  size: [0.1229, 0.057, 0.0165]
  at: [0.1441, 0.7581]
  yaw_deg: 42.1
- id: o13
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0635, 0.0635, 0.0487]
  at: [-0.1495, 0.8626]
  yaw_deg: -63.0
- id: o14
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0843, 0.0515, 0.0891]
  at: [0.0163, 0.5182]
  yaw_deg: 80.0
- id: o15
  name: bag
  color: blue
  material: plastic
  shape: bag
  size: [0.1229, 0.0573, 0.0707]
  at: [-0.2798, 0.9074]
  yaw_deg: -74.7
- id: o16
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1725, 0.0553, 0.0348]
  at: [-0.2211, 0.607]
  yaw_deg: -65.6
- id: o17
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0619, 0.0619, 0.0848]
  at: [0.2768, 0.9066]
  yaw_deg: 18.2
- id: o18
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0601, 0.0601, 0.0534]
  at: [0.0724, 0.6239]
  yaw_deg: -35.0
- id: o19
  name: bag
  color: black
  material: plastic
  shape: bag
  size: [0.1237, 0.0517, 0.09]
  at: [0.1375, 0.8578]
  yaw_deg: 16.1
- id: o20
  name: bottle
  color: light blue
  material: glass
  shape: cylinder
  size: [0.0411, 0.0411, 0.1865]
  at: [0.0327, 0.9002]
  yaw_deg: -72.5
