surface: ground
objects:
- id: o1
  name: block
  color: yellow
  material: wood
  shape: cuboid
  size: [0.0513, 0.0579, 0.0511]
  at: [0.1687, 0.5512]
  yaw_deg: 54.0
- id: o2
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0492, 0.0579, 0.0423]
  'on': o1
  yaw_deg: 54.0
- id: o3
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0492, 0.0579, 0.0457]
  'on': o2
  yaw_deg: 54.0
- id: o4
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0517, 0.0536, 0.0544]
  at: [-0.0814, 0.5679]
  yaw_deg: -83.5
- id: o5
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0405, 0.0536, 0.0741]
  'on': o4
  yaw_deg: -83.5
- id: o6
  name: block
  color: white
  material: foam
  shape: cuboid
  size: [0.0305, 0.0442, 0.0706]
  'on': o5
  yaw_deg: -83.5
- id: o7
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.21, 0.1791, 0.0864]
  at: [-0.196, 0.8745]
  yaw_deg: -22.1
- id: o8
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0626, 0.0626, 0.0495]
  'on': o7
  yaw_deg: -22.1
- id: o9
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.141, 0.1283, 0.0606]
  at: [0.0904, 0.714]
  yaw_deg: -26.8
- id: o10
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0635, 0.0635, 0.0483]
  'on': o9
  yaw_deg: -26.8
- id: o11
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1481, 0.0578, 0.033]
  at: [0.263, 0.7336]
  yaw_deg: -80.1
- id: o12
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.057, 0.057, 0.065]
  at: [0.0549, 0.8999]
  yaw_deg: -37.5
- id: o13
  name: cup
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0576, 0.0576, 0.0793]
  at: [0.2334, 0.6135]
  yaw_deg: 5.2
- id: o14
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0635, 0.0635, 0.0977]
  at: [-0.1653, 0.6571]
  yaw_deg: -54.2
- id: o15
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0473, 0.0473, 0.1182]
  at: [0.0316, 0.8312]
  yaw_deg: 69.3
- id: o16
  name: cup
  color: red
  material: glass
  shape: cylinder
  size: [0.0576, 0.0576, 0.0801]
  at: [-0.2842, 0.5159]
  yaw_deg: 80.2
