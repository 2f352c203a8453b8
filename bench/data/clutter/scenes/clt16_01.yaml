surface: ground
objects:
- id: o1
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0371, 0.0589, 0.0726]
  at: [0.2633, 0.5564]
  yaw_deg: 58.9
- id: o2
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0371, 0.0331, 0.044]
  'on': o1
  yaw_deg: 58.9
- id: o3
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.052, 0.0336, 0.0789]
  at: [0.2296, 0.8781]
  yaw_deg: 50.5
- id: o4
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.052, 0.0336, 0.0312]
  'on': o3
  yaw_deg: 50.5
- id: o5
  name: box
  color: red
  material: wood
  shape: rectangle
  size: [0.1297, 0.162, 0.0317]
  at: [-0.2395, 0.653]
  yaw_deg: -7.6
- id: o6
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0642, 0.0642, 0.0167]
  'on': o5
  yaw_deg: -7.6
- id: o7
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0583, 0.0583, 0.0588]
  'on': o5
  yaw_deg: -7.6
- id: o8
  name: bowl
  color: pink
  material: metal
  shape: bowl
  size: [0.174, 0.174, 0.0479]
  at: [0.0702, 0.794]
  yaw_deg: -40.9
- id: o9
  name: block
  color: red
  material: foam
  shape: cylinder
  size: [0.0311, 0.0311, 0.0755]
  'on': o8
  yaw_deg: -40.9
- id: o10
  name: cup
  color: blue
  material: ceramic
  shape: cylinder
  size: [0.0593, 0.0593, 0.0873]
  at: [-0.0698, 0.8113]
  yaw_deg: -49.6
- id: o11
  name: bag
  color: brown
  material: plastic
  shape: bag
  size: [0.0944, 0.0583, 0.089]
  at: [0.0769, 0.6569]
  yaw_deg: 24.9
- id: o12
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0335, 0.0451, 0.0404]
  at: [0.1138, 0.5372]
  yaw_deg: 24.1
- id: o13
  name: mug
  color: gray
  material: metal
  shape: cylinder
  size: [0.0748, 0.0577, 0.077]
  at: [-0.2429, 0.8056]
  yaw_deg: 21.0
- id: o14
  name: bottle
  color: white
  material: glass
  shape: cylinder
  size: [0.0449, 0.0449, 0.1565]
  at: [0.2874, 0.8245]
  yaw_deg: -51.1
- id: o15
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0526, 0.0526, 0.0177]
  at: [0.2071, 0.523]
  yaw_deg: 59.0
- id: o16
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0629, 0.0629, 0.0939]
  at: [-0.0949, 0.541]
  yaw_deg: 21.1
