surface: ground
objects:
- id: o1
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0362, 0.0592, 0.0767]
  at: [0.1967, 0.5086]
  yaw_deg: -46.0
- id: o2
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0362, 0.0471, 0.0251]
  'on': o1
  yaw_deg: -46.0
- id: o3
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0307, 0.0387, 0.0536]
  at: [0.1274, 0.8015]
  yaw_deg: 88.6
- id: o4
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0307, 0.0387, 0.0256]
  'on': o3
  yaw_deg: 88.6
- id: o5
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0307, 0.0301, 0.0346]
  'on': o4
  yaw_deg: 88.6
- id: o6
  name: box
  color: red
  material: plastic
  shape: cuboid
  size: [0.1623, 0.1769, 0.0701]
  at: [0.1945, 0.6497]
  yaw_deg: 30.1
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0648, 0.0648, 0.0502]
  'on': o6
  yaw_deg: 30.1
- id: o8
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0681, 0.0681, 0.0282]
  'on': o6
  yaw_deg: 30.1
- id: o9
  name: box
  color: red
  material: paper
  shape: rectangle
  size: [0.1515, 0.1108, 0.0329]
  at: [-0.0348, 0.6305]
  yaw_deg: 69.9
- id: o10
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.06, 0.06, 0.0616]
  'on': o9
  yaw_deg: 69.9
- id: o11
  name: block
  color: white
  material: foam
  shape: cuboid
  size: [0.0411, 0.0441, 0.0516]
  'on': o9
  yaw_deg: 69.9
- id: o12
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0545, 0.0545, 0.0712]
  at: [-0.0167, 0.9041]
  yaw_deg: 17.9
- id: o13
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1795, 0.0476, 0.0328]
  at: [-0.13, 0.8934]
  yaw_deg: 69.1
- id: o14
  name: mug
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0821, 0.0558, 0.0821]
  at: [0.2994, 0.8593]
  yaw_deg: 60.3
- id: o15
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0478, 0.0478, 0.1103]
  at: [0.0636, 0.7647]
  yaw_deg: -43.6
- id: o16
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.062, 0.062, 0.0975]
  at: [-0.2808, 0.782]
  yaw_deg: -76.6
