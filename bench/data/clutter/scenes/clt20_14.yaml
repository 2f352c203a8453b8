surface: ground
objects:
- id: o1
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0541, 0.047, 0.0425]
  at: [0.2617, 0.9193]
  yaw_deg: 71.5
- id: o2
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0487, 0.047, 0.0607]
  'on': o1
  yaw_deg: 71.5
- id: o3
  name: box
  color: white
  material: plastic
  shape: cuboid
  size: [0.1959, 0.1533, 0.0972]
  at: [0.037, 0.6732]
  yaw_deg: -87.8
- id: o4
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0404, 0.0323, 0.0669]
  'on': o3
  yaw_deg: -87.8
- id: o5
  name: block
  color: yellow
  material: wood
  shape: circular
  size: [0.0608, 0.0608, 0.0111]
  'on': o3
  yaw_deg: -87.8
- id: o6
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0555, 0.0555, 0.0874]
  at: [0.2978, 0.6222]
  yaw_deg: -27.2
- id: o7
  name: cup
  color: pink
  material: paper
  shape: cylinder
  size: [0.0619, 0.0619, 0.0846]
  at: [0.1845, 0.6518]
  yaw_deg: -37.7
- id: o8
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.058, 0.058, 0.0918]
  at: [-0.2371, 0.911]
  yaw_deg: 10.8
- id: o9
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0557, 0.0557, 0.0481]
  at: [-0.0965, 0.5917]
  yaw_deg: -32.0
- id: o10
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0486, 0.0486, 0.16]
  at: [0.0585, 0.9027]
  yaw_deg: -56.5
- id: o11
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0623, 0.0623, 0.027]
  at: [-0.1335, 0.775]
  yaw_deg: -1.9
- id: o12
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0497, 0.0497, 0.0814]
  at: [0.1875, 0.5268]
  yaw_deg: -18.3
- id: o13
  name: bag
  color: pink
  material: paper
  shape: rectangle
  size: [0.1043, 0.0513, 0.0159]
  at: [0.2167, 0.7735]
  yaw_deg: 3.3
- id: o14
  name: bag
  color: pink
  material: plastic
  shape: rectangle
  size: [0.0876, 0.0539, 0.011]
  at: [-0.2216, 0.5073]
  yaw_deg: 17.5
- id: o15
  name: cup
  color: red
  material: paper
  shape: cylinder
  size: [0.0612, 0.0612, 0.0881]
  at: [-0.22, 0.8321]
  yaw_deg: -51.7
- id: o16
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0569, 0.0569, 0.0838]
  at: [-0.0421, 0.5241]
  yaw_deg: -1.4
- id: o17
  name: mug
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0832, 0.0586, 0.0879]
  at: [-0.0502, 0.8752]
  yaw_deg: -19.5
- id: o18
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0545, 0.0545, 0.0798]
  at: [0.27, 0.525]
  yaw_deg: -0.7
- id: o19
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.0949, 0.0601, 0.0624]
  at: [-0.2417, 0.6953]
  yaw_deg: 84.6
- id: o20
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0446, 0.0491, 0.0579]
  at: [0.1894, 0.8574]
  yaw_deg: -44.9
