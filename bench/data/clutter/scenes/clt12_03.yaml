surface: ground
objects:
- id: o1
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0474, 0.0431, 0.0596]
  at: [-0.0005, 0.8575]
  yaw_deg: -80.2
- id: o2
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0474, 0.0431, 0.0588]
  'on': o1
  yaw_deg: -80.2
- id: o3
  name: bowl
  color: green
  material: plastic
  shape: bowl
  size: [0.1498, 0.1498, 0.0454]
  at: [0.2018, 0.8817]
  yaw_deg: 89.7
- id: o4
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0643, 0.0643, 0.0231]
  'on': o3
  yaw_deg: 89.7
- id: o5
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0525, 0.0525, 0.0803]
  at: [-0.1446, 0.7542]
  yaw_deg: -23.1
- id: o6
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0564, 0.0564, 0.0604]
  at: [-0.2294, 0.7025]
  yaw_deg: -25.9
- id: o7
  name: mug
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0823, 0.0598, 0.0774]
  at: [0.2479, 0.6846]
  yaw_deg: 7.1
- id: o8
  name: block
  color: brown
  material: plastic
  shape: rectangle
  size: [0.0413, 0.0471, 0.0218]
  at: [0.0849, 0.7052]
  yaw_deg: 15.6
- id: o9
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0579, 0.046, 0.0296]
  at: [0.1502, 0.7702]
  yaw_deg: -23.8
- id: o10
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0553, 0.0553, 0.0522]
  at: [-0.1325, 0.8642]
  yaw_deg: 42.7
- id: o11
  name: bottle
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0469, 0.0469, 0.1266]
  at: [0.002, 0.7302]
  yaw_deg: -51.0
- id: o12
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0534, 0.0534, 0.0275]
  at: [-0.1032, 0.6093]
  yaw_deg: 21.1
