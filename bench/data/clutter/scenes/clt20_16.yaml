surface: ground
objects:
- id: o1
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0428, 0.0321, 0.0278]
  at: [-0.0286, 0.8515]
  yaw_deg: 45.9
- id: o2
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0428, 0.0321, 0.0512]
  'on': o1
  yaw_deg: 45.9
- id: o3
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0428, 0.0321, 0.0488]
  'on': o2
  yaw_deg: 45.9
- id: o4
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0503, 0.051, 0.0309]
  at: [-0.1824, 0.9081]
  yaw_deg: 75.6
- id: o5
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.033, 0.051, 0.0799]
  'on': o4
  yaw_deg: 75.6
- id: o6
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0312, 0.0305, 0.0591]
  'on': o5
  yaw_deg: 75.6
- id: o7
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1753, 0.1455, 0.0889]
  at: [0.13, 0.8845]
  yaw_deg: -29.7
- id: o8
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0356, 0.0411, 0.0581]
  'on': o7
  yaw_deg: -29.7
- id: o9
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0644, 0.0644, 0.0242]
  'on': o7
  yaw_deg: -29.7
- id: o10
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0657, 0.0657, 0.0605]
  at: [-0.0601, 0.5527]
  yaw_deg: 2.0
- id: o11
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0513, 0.0513, 0.0837]
  at: [-0.2617, 0.9003]
  yaw_deg: -47.5
- id: o12
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0579, 0.0579, 0.0954]
  at: [0.2746, 0.7552]
  yaw_deg: -2.8
- id: o13
  name: bag
  color: red
  material: plastic
  shape: rectangle
  size: [0.1529, 0.0583, 0.0148]
  at: [-0.1658, 0.6455]
  yaw_deg: 61.2
- id: o14
  name: cup
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0568, 0.0568, 0.0873]
  at: [0.1437, 0.5643]
  yaw_deg: -49.4
- id: o15
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1615, 0.0571, 0.0292]
  at: [-0.2452, 0.8135]
  yaw_deg: -10.1
- id: o16
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0628, 0.0628, 0.0209]
  at: [0.0499, 0.7492]
  yaw_deg: 71.1
- id: o17
  name: bag
  color: brown
  material: fabric
  shape: bag
  size: [0.1153, 0.0494, 0.077]
  at: [-0.2991, 0.6338]
  yaw_deg: 67.1
- id: o18
  name: bag
  color: blue
  material: plastic
  shape: rectangle
  size: [0.1404, 0.0454, 0.0139]
  at: [0.2528, 0.521]
  yaw_deg: 2.8
- id: o19
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0587, 0.0587, 0.0526]
  at: [0.2086, 0.6799]
  yaw_deg: -57.2
- id: o20
  name: bottle
  color: light blue
  material: plastic
  shape: cylinder
  size: [0.0534, 0.0534, 0.1868]
  at: [-0.1032, 0.7442]
  yaw_deg: 74.2
