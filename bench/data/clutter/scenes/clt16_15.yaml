surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0455, 0.0449, 0.0607]
  at: [0.005, 0.5679]
  yaw_deg: 81.0
- id: o2
  name: block
  color: dark green
  material: wood
  shape: cuboid
  size: [0.0455, 0.0449, 0.0428]
  'on': o1
  yaw_deg: 81.0
- id: o3
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0401, 0.0363, 0.0352]
  'on': o2
  yaw_deg: 81.0
- id: o4
  name: box
  color: blue
  material: plastic
  shape: cuboid
  size: [0.185, 0.1556, 0.0839]
  at: [-0.1131, 0.826]
  yaw_deg: -71.5
- id: o5
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0549, 0.0549, 0.0237]
  'on': o4
  yaw_deg: -71.5
- id: o6
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0604, 0.0604, 0.0603]
  'on': o4
  yaw_deg: -71.5
- id: o7
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1664, 0.0542, 0.0285]
  at: [-0.0689, 0.6221]
  yaw_deg: 19.9
- id: o8
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0488, 0.0488, 0.0655]
  at: [-0.2996, 0.8799]
  yaw_deg: 23.0
- id: o9
  name: mug
  color: gray
  material: ceramic
  shape: cylinder
  size: [0.0848, 0.0525, 0.0732]
  at: [0.1412, 0.7684]
  yaw_deg: -15.1
- id: o10
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.167, 0.055, 0.0293]
  at: [0.2008, 0.5314]
  yaw_deg: 30.1
- id: o11
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.058, 0.058, 0.0977]
  at: [-0.198, 0.6598]
  yaw_deg: 31.2
- id: o12
  name: bottle
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0497, 0.0497, 0.1411]
  at: [-0.2725, 0.7034]
  yaw_deg: 9.2
- id: o13
  name: block
  color: blue
  material: plastic
  shape: cuboid
  size: [0.0431, 0.0475, 0.0575]
  at: [-0.1594, 0.5016]
  yaw_deg: 81.2
- id: o14
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1677, 0.0433, 0.0306]
  at: [0.2695, 0.8207]
  yaw_deg: -16.3
- id: o15
  name: cup
  color: pink
  material: plastic
  shape: cylinder
  size: [0.0551, 0.0551, 0.0863]
  at: [0.1872, 0.6466]
  yaw_deg: 5.3
- id: o16
  name: bag
  color: white
  material: paper
  shape: bag
  size: [0.1227, 0.0506, 0.0627]
  at: [0.0649, 0.8233]
  yaw_deg: 48.7
