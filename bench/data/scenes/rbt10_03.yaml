surface: ground
objects:
- id: o1
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0636, 0.0636, 0.0673]
  at: [-0.2128, 0.8667]
  yaw_deg: -72.0
- id: o2
  name: block
  color: yellow
  material: plastic
  shape: rectangle
  size: [0.0495, 0.0615, 0.0201]
  at: [-0.1241, 0.78]
  yaw_deg: -54.7
- id: o3
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0686, 0.0686, 0.0275]
  at: [-0.2893, 0.7574]
  yaw_deg: 80.8
- id: o4
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0353, 0.0484, 0.0754]
  at: [0.1757, 0.5085]
  yaw_deg: 60.9
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0576, 0.0576, 0.0545]
  at: [0.1514, 0.919]
  yaw_deg: -38.7
- id: o6
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1627, 0.0485, 0.0337]
  at: [0.0725, 0.6204]
  yaw_deg: 82.9
- id: o7
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1649, 0.1751, 0.0504]
  at: [0.2646, 0.745]
  yaw_deg: -0.9
- id: o8
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0552, 0.0552, 0.115]
  at: [0.2845, 0.5524]
  yaw_deg: -71.4
- id: o9
  name: mug
  color: black
  material: ceramic
  shape: cylinder
  size: [0.0746, 0.0574, 0.0656]
  at: [-0.019, 0.9091]
  yaw_deg: -60.8
- id: o10
  name: bowl
  color: red
  material: plastic
  shape: bowl
  size: [0.1785, 0.1785, 0.0766]
  at: [-0.1317, 0.5637]
  yaw_deg: 89.7
