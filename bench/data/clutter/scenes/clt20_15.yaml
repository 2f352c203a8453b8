surface: ground
objects:
- id: o1
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0449, 0.0478, 0.0399]
  at: [0.2962, 0.6043]
  yaw_deg: 70.8
- id: o2
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0449, 0.0403, 0.0563]
  'on': o1
  yaw_deg: 70.8
- id: o3
  name: box
  color: white
  material: paper
  shape: rectangle
  size: [0.1854, 0.1641, 0.0319]
  at: [-0.1262, 0.8127]
  yaw_deg: 84.8
- id: o4
  name: block
  color: white
  material: plastic
  shape: rectangle
  size: [0.072, 0.0358, 0.0218]
  'on': o3
  yaw_deg: 84.8
- id: o5
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0577, 0.0577, 0.0595]
  'on': o3
  yaw_deg: 84.8
- id: o6
  name: box
  color: brown
  material: plastic
  shape: cuboid
  size: [0.1603, 0.1586, 0.0934]
  at: [-0.2915, 0.5128]
  yaw_deg: -35.9
- id: o7
  name: block
  color: red
  material: plastic
  shape: rectangle
  size: [0.0472, 0.0612, 0.0155]
  'on': o6
  yaw_deg: -35.9
- id: o8
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0514, 0.0514, 0.0172]
  at: [-0.2541, 0.7082]
  yaw_deg: 22.3
- id: o9
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0628, 0.0628, 0.0197]
  at: [0.2117, 0.5333]
  yaw_deg: -80.5
- id: o10
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0528, 0.0528, 0.0839]
  at: [0.2905, 0.8401]
  yaw_deg: -55.4
- id: o11
  name: block
  color: black
  material: wood
  shape: circular
  size: [0.0579, 0.0579, 0.0181]
  at: [0.0814, 0.8988]
  yaw_deg: 89.1
- id: o12
  name: mug
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0846, 0.0587, 0.089]
  at: [0.0314, 0.759]
  yaw_deg: 23.4
- id: o13
  name: cup
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0529, 0.0529, 0.0973]
  at: [0.1315, 0.8521]
  yaw_deg: 25.0
- id: o14
  name: block
  color: orange
  material: wood
  shape: arch
  size: [0.0639, 0.0585, 0.0432]
  at: [-0.2577, 0.7927]
  yaw_deg: 3.7
- id: o15
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0608, 0.0608, 0.1718]
  at: [-0.1389, 0.6363]
  yaw_deg: -67.5
- id: o16
  name: block
  color: dark green
  material: plastic
  shape: cylinder
  size: [0.0518, 0.0518, 0.0718]
  at: [0.2428, 0.6837]
  yaw_deg: -4.9
- id: o17
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0618, 0.0618, 0.0684]
  at: [-0.2671, 0.9096]
  yaw_deg: -32.8
- id: o18
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0485, 0.0485, 0.1194]
  at: [-0.0418, 0.5405]
  yaw_deg: 21.1
- id: o19
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1861, 0.0476, 0.0311]
  at: [0.1473, 0.7216]
  yaw_deg: 20.0
- id: o20
  name: mug
  color: red
  material: plastic
  shape: cylinder
  size: [0.0841, 0.0534, 0.0752]
  at: [0.1642, 0.6304]
  yaw_deg: -14.0
