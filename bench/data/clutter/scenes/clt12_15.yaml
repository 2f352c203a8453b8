surface: ground
objects:
- id: o1
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0438, 0.0431, 0.0714]
  at: [-0.0288, 0.7378]
  yaw_deg: -50.0
- id: o2
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0438, 0.0392, 0.0604]
  'on': o1
  yaw_deg: -50.0
- id: o3
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.2114, 0.1747, 0.0748]
  at: [-0.1441, 0.9072]
  yaw_deg: 49.8
- id: o4
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.064, 0.064, 0.0277]
  'on': o3
  yaw_deg: 49.8
- id: o5
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0602, 0.0602, 0.028]
  'on': o3
  yaw_deg: 49.8
- id: o6
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1807, 0.117, 0.0665]
  at: [0.2474, 0.7629]
  yaw_deg: 64.0
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0587, 0.0587, 0.0552]
  'on': o6
  yaw_deg: 64.0
- id: o8
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0681, 0.0681, 0.028]
  'on': o6
  yaw_deg: 64.0
- id: o9
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0329, 0.0621, 0.0419]
  at: [0.0433, 0.5357]
  yaw_deg: 88.9
- id: o10
  name: bag
  color: blue
  material: paper
  shape: bag
  size: [0.1051, 0.0476, 0.0855]
  at: [0.0468, 0.6924]
  yaw_deg: 10.7
- id: o11
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0617, 0.0617, 0.0951]
  at: [-0.0721, 0.6294]
  yaw_deg: -13.1
- id: o12
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0594, 0.0594, 0.0516]
  at: [-0.2592, 0.6883]
  yaw_deg: 58.8
