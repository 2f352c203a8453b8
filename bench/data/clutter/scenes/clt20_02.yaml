surface: ground
objects:
- id: o1
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0606, 0.0342, 0.0613]
  at: [0.1817, 0.8591]
  yaw_deg: 72.2
- id: o2
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0606, 0.0342, 0.0406]
  'on': o1
  yaw_deg: 72.2
- id: o3
  name: box
  color: brown
  material: paper
  shape: rectangle
  size: [0.1375, 0.1617, 0.0365]
  at: [0.0178, 0.5072]
  yaw_deg: -49.5
- id: o4
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0637, 0.0637, 0.0256]
  'on': o3
  yaw_deg: -49.5
- id: o5
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1505, 0.1665, 0.0978]
  at: [0.0413, 0.7633]
  yaw_deg: 60.1
- id: o6
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0317, 0.0455, 0.0495]
  'on': o5
  yaw_deg: 60.1
- id: o7
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.148, 0.0513, 0.0337]
  at: [-0.2892, 0.8314]
  yaw_deg: -18.8
- id: o8
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0487, 0.0487, 0.1168]
  at: [0.2954, 0.6568]
  yaw_deg: 89.8
- id: o9
  name: cup
  color: pink
  material: plastic
  shape: cylinder
  size: [0.0555, 0.0555, 0.0604]
  at: [-0.2826, 0.5454]
  yaw_deg: 55.3
- id: o10
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0559, 0.0559, 0.0298]
  at: [0.255, 0.5526]
  yaw_deg: -31.7
- id: o11
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0634, 0.0634, 0.0593]
  at: [0.1475, 0.6533]
  yaw_deg: -81.9
- id: o12
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0612, 0.0612, 0.0633]
  at: [-0.0605, 0.6246]
  yaw_deg: -89.5
- id: o13
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0508, 0.0508, 0.1012]
  at: [0.0149, 0.6488]
  yaw_deg: 26.0
- id: o14
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.047, 0.047, 0.1309]
  at: [-0.0806, 0.7022]
  yaw_deg: 60.3
- id: o15
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0538, 0.0538, 0.0799]
  at: [0.0274, 0.9176]
  yaw_deg: 40.3
- id: o16
  name: cup
  color: blue
  material: glass
  shape: cylinder
  size: [0.0541, 0.0541, 0.0763]
  at: [-0.2196, 0.6422]
  yaw_deg: 83.7
- id: o17
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1421, 0.0536, 0.0291]
  at: [-0.174, 0.5775]
  yaw_deg: 2.6
- id: o18
  name: bag
  color: brown
  material: paper
  shape: bag
  size: [0.1197, 0.0552, 0.0683]
  at: [-0.0988, 0.8776]
  yaw_deg: -17.5
- id: o19
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0623, 0.0623, 0.0761]
  at: [-0.2093, 0.7281]
  yaw_deg: 48.8
- id: o20
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1752, 0.0586, 0.0343]
  at: [0.2608, 0.814]
  yaw_deg: 71.4
