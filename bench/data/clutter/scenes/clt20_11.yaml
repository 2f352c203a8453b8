surface: ground
objects:
- id: o1
  name: block
  color: white
  material: foam
  shape: cuboid
  size: [0.0342, 0.0417, 0.0551]
  at: [0.1535, 0.643]
  yaw_deg: 76.3
- id: o2
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0342, 0.0417, 0.0656]
  'on': o1
  yaw_deg: 76.3
- id: o3
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.0342, 0.0417, 0.0648]
  'on': o2
  yaw_deg: 76.3
- id: o4
  name: block
  color: blue
  material: wood
  shape: cuboid
  size: [0.0496, 0.0395, 0.0756]
  at: [0.1755, 0.8931]
  yaw_deg: -74.1
- id: o5
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.04, 0.0325, 0.0734]
  'on': o4
  yaw_deg: -74.1
- id: o6
  name: box
  color: brown
  material: wood
  shape: cuboid
  size: [0.1833, 0.1004, 0.0524]
  at: [0.2921, 0.7881]
  yaw_deg: -79.5
- id: o7
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0332, 0.0571, 0.0747]
  'on': o6
  yaw_deg: -79.5
- id: o8
  name: bag
  color: white
  material: fabric
  shape: bag
  size: [0.105, 0.0488, 0.09]
  at: [-0.0138, 0.7872]
  yaw_deg: 14.4
- id: o9
  name: cup
  color: red
  material: paper
  shape: cylinder
  size: [0.0625, 0.0625, 0.0969]
  at: [0.2947, 0.5288]
  yaw_deg: 5.5
- id: o10
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1326, 0.0431, 0.0285]
  at: [-0.135, 0.6225]
  yaw_deg: -42.2
- id: o11
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0548, 0.0548, 0.1868]
  at: [-0.1188, 0.7158]
  yaw_deg: 71.0
- id: o12
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0523, 0.0523, 0.1126]
  at: [0.1317, 0.7356]
  yaw_deg: 4.4
- id: o13
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.064, 0.064, 0.0608]
  at: [0.0061, 0.7017]
  yaw_deg: -80.5
- id: o14
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0636, 0.0636, 0.0633]
  at: [-0.2893, 0.7133]
  yaw_deg: -63.1
- id: o15
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0633, 0.0633, 0.0593]
  at: [0.0669, 0.9041]
  yaw_deg: 60.6
- id: o16
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0631, 0.0631, 0.0636]
  at: [-0.2686, 0.601]
  yaw_deg: -67.8
- id: o17
  name: bag
  color: blue
  material: plastic
  shape: bag
  size: [0.1143, 0.0544, 0.0931]
  at: [-0.2351, 0.8465]
  yaw_deg: -23.8
- id: o18
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0638, 0.0638, 0.0822]
  at: [-0.0277, 0.5126]
  yaw_deg: -85.2
- id: o19
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.056, 0.056, 0.0765]
  at: [0.0905, 0.6018]
  yaw_deg: -71.3
- id: o20
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0595, 0.0595, 0.0529]
  at: [-0.1037, 0.8886]
  yaw_deg: -50.3
