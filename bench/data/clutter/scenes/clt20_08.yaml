surface: ground
objects:
- id: o1
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0641, 0.0568, 0.0512]
  at: [0.1676, 0.8238]
  yaw_deg: 89.3
- id: o2
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0314, 0.0403, 0.0497]
  'on': o1
  yaw_deg: 89.3
- id: o3
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0377, 0.0458, 0.076]
  at: [0.238, 0.7313]
  yaw_deg: -21.8
- id: o4
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0324, 0.0458, 0.0255]
  'on': o3
  yaw_deg: -21.8
- id: o5
  name: bowl
  color: black
  material: wood
  shape: bowl
  size: [0.1247, 0.1247, 0.0692]
  at: [0.0155, 0.8277]
  yaw_deg: -20.9
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0631, 0.0631, 0.0578]
  'on': o5
  yaw_deg: -20.9
- id: o7
  name: mug
  color: black
  material: metal
  shape: cylinder
  size: [0.0682, 0.0576, 0.0823]
  at: [-0.2773, 0.83]
  yaw_deg: -74.5
- id: o8
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0573, 0.0573, 0.0633]
  at: [-0.2362, 0.5127]
  yaw_deg: 34.0
- id: o9
  name: block
  color: blue
  material: wood
  shape: cuboid
  size: [0.0612, 0.0386, 0.0793]
  at: [0.2586, 0.9148]
  yaw_deg: -11.3
- id: o10
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0628, 0.0628, 0.0503]
  at: [-0.1491, 0.6646]
  yaw_deg: -32.9
- id: o11
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0645, 0.0645, 0.081]
  at: [-0.1983, 0.8546]
  yaw_deg: 71.1
- id: o12
  name: mug
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0825, 0.0534, 0.0841]
  at: [-0.1354, 0.5477]
  yaw_deg: 0.5
- id: o13
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.057, 0.057, 0.0724]
  at: [-0.2707, 0.6324]
  yaw_deg: -71.5
- id: o14
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0454, 0.0454, 0.1034]
  at: [-0.1309, 0.8097]
  yaw_deg: 2.4
- id: o15
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0639, 0.0639, 0.0577]
  at: [0.2964, 0.686]
  yaw_deg: 82.4
- id: o16
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0612, 0.0612, 0.0656]
  at: [0.2009, 0.6236]
  yaw_deg: -13.0
- id: o17
  name: bag
  color: white
  material: paper
  shape: bag
  size: [0.0982, 0.0563, 0.1027]
  at: [0.2582, 0.5165]
  yaw_deg: -11.5
- id: o18
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.0464, 0.0599, 0.052]
  at: [0.0019, 0.6238]
  yaw_deg: -55.1
- id: o19
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0634, 0.0634, 0.0749]
  at: [0.1479, 0.525]
  yaw_deg: -72.8
- id: o20
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0518, 0.0518, 0.0811]
  at: [-0.0441, 0.7133]
  yaw_deg: -22.8
