surface: ground
objects:
- id: o1
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0421, 0.0528, 0.0377]
  at: [-0.2317, 0.5282]
  yaw_deg: 66.3
- id: o2
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0421, 0.0467, 0.0451]
  'on': o1
  yaw_deg: 66.3
- id: o3
  name: box
  color: blue
  material: paper
  shape: cuboid
  size: [0.1879, 0.1115, 0.0692]
  at: [0.0549, 0.8198]
  yaw_deg: -32.6
- id: o4
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0584, 0.0584, 0.0571]
  'on': o3
  yaw_deg: -32.6
- id: o5
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0615, 0.0327, 0.0498]
  'on': o3
  yaw_deg: -32.6
- id: o6
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1758, 0.1174, 0.099]
  at: [-0.0325, 0.6942]
  yaw_deg: -28.5
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0594, 0.0594, 0.0552]
  'on': o6
  yaw_deg: -28.5
- id: o8
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0583, 0.0583, 0.0935]
  at: [0.2535, 0.6044]
  yaw_deg: 2.7
- id: o9
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0557, 0.0557, 0.1306]
  at: [-0.1758, 0.6648]
  yaw_deg: 13.3
- id: o10
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1751, 0.0473, 0.0318]
  at: [0.2729, 0.8415]
  yaw_deg: -18.1
- id: o11
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1426, 0.0555, 0.0357]
  at: [0.1423, 0.6669]
  yaw_deg: 19.2
- id: o12
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0552, 0.0552, 0.0527]
  at: [-0.1803, 0.9164]
  yaw_deg: 15.5
- id: o13
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0557, 0.0557, 0.0543]
  at: [-0.0986, 0.5488]
  yaw_deg: 70.0
- id: o14
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.058, 0.058, 0.0552]
  at: [-0.2503, 0.7394]
  yaw_deg: 70.9
- id: o15
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0526, 0.0526, 0.0537]
  at: [-0.2083, 0.8436]
  yaw_deg: -41.0
- id: o16
  name: block
  color: orange
  material: plastic
  shape: arch
  size: [0.0732, 0.0416, 0.0374]
  at: [0.1774, 0.5121]
  yaw_deg: 40.5
