surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0518, 0.0638, 0.0641]
  at: [-0.0552, 0.5475]
  yaw_deg: -77.9
- id: o2
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0504, 0.0416, 0.062]
  'on': o1
  yaw_deg: -77.9
- id: o3
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0599, 0.0585, 0.048]
  at: [0.1026, 0.8704]
  yaw_deg: -72.4
- id: o4
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0536, 0.0409, 0.0574]
  'on': o3
  yaw_deg: -72.4
- id: o5
  name: box
  color: white
  material: wood
  shape: cuboid
  size: [0.1659, 0.1714, 0.0986]
  at: [-0.0514, 0.7884]
  yaw_deg: -2.2
- id: o6
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0545, 0.0545, 0.0537]
  'on': o5
  yaw_deg: -2.2
- id: o7
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0516, 0.0516, 0.0177]
  'on': o5
  yaw_deg: -2.2
- id: o8
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1444, 0.0524, 0.0333]
  at: [0.0768, 0.5466]
  yaw_deg: -57.8
- id: o9
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0636, 0.0636, 0.0825]
  at: [0.1213, 0.6847]
  yaw_deg: -48.5
- id: o10
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.0811, 0.0451, 0.0745]
  at: [-0.1304, 0.6432]
  yaw_deg: 71.2
- id: o11
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0539, 0.0539, 0.0181]
  at: [0.2988, 0.9182]
  yaw_deg: -31.7
- id: o12
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0519, 0.0519, 0.08]
  at: [0.1678, 0.5709]
  yaw_deg: 13.7
- id: o13
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0558, 0.0558, 0.119]
  at: [0.1792, 0.8864]
  yaw_deg: 3.1
- id: o14
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0578, 0.0578, 0.0618]
  at: [-0.2742, 0.6962]
  yaw_deg: 18.4
- id: o15
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1414, 0.0508, 0.0318]
  at: [-0.2735, 0.8677]
  yaw_deg: -73.7
- id: o16
  name: bag
  color: red
  material: fabric
  shape: bag
  size: [0.0844, 0.0479, 0.0619]
  at: [-0.198, 0.7416]
  yaw_deg: -64.0
