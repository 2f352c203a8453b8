surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0337, 0.0574, 0.0256]
  at: [-0.16, 0.9152]
  yaw_deg: -78.9
- id: o2
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0337, 0.0561, 0.0314]
  'on': o1
  yaw_deg: -78.9
- id: o3
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.0337, 0.0358, 0.0685]
  'on': o2
  yaw_deg: -78.9
- id: o4
  name: bowl
  color: red
  material: wood
  shape: bowl
  size: [0.1237, 0.1237, 0.0491]
  at: [-0.0518, 0.782]
  yaw_deg: -56.2
- id: o5
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0593, 0.0593, 0.0612]
  'on': o4
  yaw_deg: -56.2
- id: o6
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0575, 0.0575, 0.0785]
  at: [0.2333, 0.8785]
  yaw_deg: 68.1
- id: o7
  name: bag
  color: white
  material: plastic
  shape: bag
  size: [0.1251, 0.048, 0.0656]
  at: [0.1687, 0.683]
  yaw_deg: -55.4
- id: o8
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0622, 0.0622, 0.081]
  at: [-0.1496, 0.8412]
  yaw_deg: -49.5
- id: o9
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0538, 0.0538, 0.1466]
  at: [0.0839, 0.8844]
  yaw_deg: -42.4
- id: o10
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0517, 0.0517, 0.0681]
  at: [0.0226, 0.5508]
  yaw_deg: -83.5
- id: o11
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0491, 0.0486, 0.0359]
  at: [-0.0893, 0.6422]
  yaw_deg: 23.5
- id: o12
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0575, 0.0575, 0.0775]
  at: [-0.1477, 0.5587]
  yaw_deg: 7.1
- id: o13
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0606, 0.0606, 0.0554]
  at: [-0.1936, 0.7806]
  yaw_deg: -33.9
- id: o14
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0574, 0.0574, 0.1043]
  at: [-0.0461, 0.5314]
  yaw_deg: -53.5
- id: o15
  name: mug
  color: gray
  material: metal
  shape: cylinder
  size: [0.0692, 0.0568, 0.0671]
  at: [-0.2841, 0.7119]
  yaw_deg: 75.7
- id: o16
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0635, 0.0635, 0.0461]
  at: [0.1489, 0.8122]
  yaw_deg: -63.1
