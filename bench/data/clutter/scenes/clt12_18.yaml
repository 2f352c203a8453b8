surface: ground
objects:
- id: o1
  name: block
  color: white
  material: foam
  shape: cuboid
  size: [0.0624, 0.0575, 0.0649]
  at: [-0.2302, 0.6838]
  yaw_deg: 87.2
- id: o2
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0534, 0.0503, 0.0366]
  'on': o1
  yaw_deg: 87.2
- id: o3
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0515, 0.042, 0.0492]
  'on': o2
  yaw_deg: 87.2
- id: o4
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0576, 0.0377, 0.063]
  at: [-0.1179, 0.7065]
  yaw_deg: 63.4
- id: o5
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0482, 0.0377, 0.064]
  'on': o4
  yaw_deg: 63.4
- id: o6
  name: box
  color: white
  material: plastic
  shape: cuboid
  size: [0.1436, 0.1722, 0.0779]
  at: [0.1598, 0.552]
  yaw_deg: 50.6
- id: o7
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0626, 0.0626, 0.0592]
  'on': o6
  yaw_deg: 50.6
- id: o8
  name: block
  color: white
  material: wood
  shape: arch
  size: [0.0474, 0.0628, 0.0338]
  at: [-0.1839, 0.5499]
  yaw_deg: 42.8
- id: o9
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1823, 0.0541, 0.0327]
  at: [0.1071, 0.7419]
  yaw_deg: 35.8
- id: o10
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.063, 0.063, 0.0775]
  at: [0.0147, 0.8061]
  yaw_deg: -21.6
- id: o11
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0559, 0.0611, 0.0475]
  at: [0.2856, 0.7739]
  yaw_deg: 51.9
- id: o12
  name: mug
  color: red
  material: metal
  shape: cylinder
  size: [0.0729, 0.0556, 0.0795]
  at: [-0.2276, 0.9099]
  yaw_deg: 52.8
