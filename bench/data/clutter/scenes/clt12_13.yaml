surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0584, 0.0585, 0.0706]
  at: [-0.0189, 0.7535]
  yaw_deg: 69.7
- id: o2
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0395, 0.0381, 0.0508]
  'on': o1
  yaw_deg: 69.7
- id: o3
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0395, 0.0381, 0.0317]
  'on': o2
  yaw_deg: 69.7
- id: o4
  name: box
  color: brown
  material: plastic
  shape: cuboid
  size: [0.199, 0.1685, 0.0904]
  at: [-0.1169, 0.9034]
  yaw_deg: -61.8
- id: o5
  name: block
  color: blue
  material: wood
  shape: circular
  size: [0.038, 0.038, 0.0175]
  'on': o4
  yaw_deg: -61.8
- id: o6
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0603, 0.0603, 0.0578]
  at: [0.2777, 0.6773]
  yaw_deg: 86.6
- id: o7
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0556, 0.0556, 0.0785]
  at: [0.0668, 0.9179]
  yaw_deg: 72.0
- id: o8
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0467, 0.0467, 0.1006]
  at: [-0.1199, 0.5473]
  yaw_deg: 22.7
- id: o9
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0573, 0.0573, 0.0602]
  at: [0.1808, 0.7891]
  yaw_deg: -6.0
- id: o10
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0576, 0.0576, 0.0782]
  at: [-0.1977, 0.549]
  yaw_deg: 19.9
- id: o11
  name: cup
  color: yellow
  material: ceramic
  shape: cylinder
  size: [0.0622, 0.0622, 0.0968]
  at: [-0.2531, 0.7]
  yaw_deg: -2.6
- id: o12
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0538, 0.0538, 0.0833]
  at: [0.1213, 0.8481]
  yaw_deg: 60.1
