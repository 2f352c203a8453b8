surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: wood
  shape: cuboid
  size: [0.0318, 0.0619, 0.0674]
  at: [0.2734, 0.7747]
  yaw_deg: -30.0
- id: o2
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0318, 0.0615, 0.0628]
  'on': o1
  yaw_deg: -30.0
- id: o3
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0318, 0.0615, 0.0312]
  'on': o2
  yaw_deg: -30.0
- id: o4
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0417, 0.0606, 0.071]
  at: [-0.0049, 0.5439]
  yaw_deg: 40.1
- id: o5
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0417, 0.0606, 0.0262]
  'on': o4
  yaw_deg: 40.1
- id: o6
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0417, 0.0455, 0.036]
  'on': o5
  yaw_deg: 40.1
- id: o7
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1609, 0.1526, 0.0601]
  at: [-0.2762, 0.781]
  yaw_deg: 55.1
- id: o8
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0449, 0.0611, 0.0464]
  'on': o7
  yaw_deg: 55.1
- id: o9
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0561, 0.0561, 0.0547]
  'on': o7
  yaw_deg: 55.1
- id: o10
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0568, 0.0568, 0.0584]
  at: [-0.041, 0.6216]
  yaw_deg: 8.4
- id: o11
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0542, 0.0542, 0.0522]
  at: [0.0232, 0.7624]
  yaw_deg: -78.4
- id: o12
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0613, 0.0613, 0.0514]
  at: [-0.1081, 0.7172]
  yaw_deg: -64.6
