surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0506, 0.0462, 0.0742]
  at: [0.211, 0.587]
  yaw_deg: -89.1
- id: o2
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0487, 0.0462, 0.0393]
  'on': o1
  yaw_deg: -89.1
- id: o3
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0603, 0.0526, 0.0356]
  at: [0.0956, 0.9066]
  yaw_deg: -62.8
- id: o4
  name: block
  color: dark green
  material: wood
  shape: cuboid
  size: [0.0471, 0.038, 0.0528]
  'on': o3
  yaw_deg: -62.8
- id: o5
  name: box
  color: blue
  material: paper
  shape: cuboid
  size: [0.1757, 0.1711, 0.0579]
  at: [-0.1627, 0.7989]
  yaw_deg: -49.3
- id: o6
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.0469, 0.0582, 0.0651]
  'on': o5
  yaw_deg: -49.3
- id: o7
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1455, 0.0507, 0.0324]
  at: [0.1356, 0.614]
  yaw_deg: -80.6
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0578, 0.0578, 0.0634]
  at: [0.2858, 0.8037]
  yaw_deg: -36.4
- id: o9
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0423, 0.0423, 0.1505]
  at: [0.0546, 0.8473]
  yaw_deg: 11.7
- id: o10
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0593, 0.0593, 0.0469]
  at: [-0.0192, 0.8349]
  yaw_deg: -2.5
- id: o11
  name: bag
  color: white
  material: fabric
  shape: bag
  size: [0.0811, 0.0461, 0.0676]
  at: [0.0286, 0.5047]
  yaw_deg: -34.2
- id: o12
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0528, 0.0528, 0.0729]
  at: [-0.2732, 0.7167]
  yaw_deg: -84.9
- id: o13
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0653, 0.0653, 0.0617]
  at: [-0.2858, 0.6088]
  yaw_deg: -1.9
- id: o14
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0433, 0.0433, 0.1337]
  at: [0.1389, 0.7235]
  yaw_deg: 43.0
- id: o15
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0473, 0.0473, 0.108]
  at: [0.2366, 0.7346]
  yaw_deg: -3.8
- id: o16
  name: bag
  color: red
  material: paper
  shape: bag
  size: [0.0925, 0.0553, 0.0919]
  at: [0.1503, 0.8103]
  yaw_deg: 1.7
- id: o17
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0657, 0.0657, 0.0604]
  at: [-0.0149, 0.6567]
  yaw_deg: -33.1
- id: o18
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0587, 0.0587, 0.018]
  at: [0.0613, 0.6303]
  yaw_deg: -69.8
- id: o19
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1621, 0.0406, 0.0303]
  at: [-0.1187, 0.5542]
  yaw_deg: -73.5
- id: o20
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0476, 0.0476, 0.1155]
  at: [0.052, 0.7522]
  yaw_deg: -85.4
