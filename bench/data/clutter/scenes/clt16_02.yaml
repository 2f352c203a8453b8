surface: ground
objects:
- id: o1
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0301, 0.0351, 0.0629]
  at: [-0.1214, 0.5089]
  yaw_deg: -87.6
- id: o2
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0301, 0.0351, 0.0707]
  'on': o1
  yaw_deg: -87.6
- id: o3
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0301, 0.0351, 0.0268]
  'on': o2
  yaw_deg: -87.6
- id: o4
  name: bowl
  color: black
  material: ceramic
  shape: bowl
  size: [0.1225, 0.1225, 0.0655]
  at: [-0.0176, 0.6634]
  yaw_deg: 5.3
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0564, 0.0564, 0.0557]
  'on': o4
  yaw_deg: 5.3
- id: o6
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0594, 0.0594, 0.0738]
  at: [-0.0359, 0.8473]
  yaw_deg: -23.9
- id: o7
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.065, 0.065, 0.0551]
  at: [0.0914, 0.879]
  yaw_deg: -76.7
- id: o8
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0577, 0.0312, 0.0558]
  at: [-0.2544, 0.7377]
  yaw_deg: -34.2
- id: o9
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0559, 0.0559, 0.0615]
  at: [0.2822, 0.9125]
  yaw_deg: -49.4
- id: o10
  name: mug
  color: white
  material: metal
  shape: cylinder
  size: [0.0849, 0.057, 0.0782]
  at: [0.1755, 0.8162]
  yaw_deg: -59.0
- id: o11
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0593, 0.0593, 0.0637]
  at: [0.2825, 0.8062]
  yaw_deg: 30.9
- id: o12
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0527, 0.0527, 0.0674]
  at: [0.072, 0.7374]
  yaw_deg: -45.7
- id: o13
  name: bag
  color: brown
  material: fabric
  shape: bag
  size: [0.1051, 0.0615, 0.0846]
  at: [0.2188, 0.6052]
  yaw_deg: 59.2
- id: o14
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0572, 0.0572, 0.0792]
  at: [-0.1622, 0.6084]
  yaw_deg: -55.5
- id: o15
  name: cup
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0626, 0.0626, 0.0987]
  at: [0.0854, 0.5501]
  yaw_deg: -61.8
- id: o16
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0586, 0.0586, 0.0835]
  at: [-0.2946, 0.5449]
  yaw_deg: -34.0
