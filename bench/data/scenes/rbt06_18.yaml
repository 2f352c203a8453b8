surface: ground
objects:
- id: o1
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0581, 0.0581, 0.0962]
  at: [0.2461, 0.5723]
  yaw_deg: -21.0
- id: o2
  name: bucket
  color: gray
  material: plastic
  shape: cylinder
  size: [0.1413, 0.1413, 0.1436]
  at: [0.1099, 0.7702]
  yaw_deg: 58.2
- id: o3
  name: mug
  color: gray
  material: plastic
  shape: cylinder
  size: [0.0775, 0.0613, 0.0686]
  at: [-0.1915, 0.8875]
  yaw_deg: -82.3
- id: o4
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0558, 0.0558, 0.0485]
  at: [0.2893, 0.8911]
  yaw_deg: -19.0
- id: o5
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0534, 0.0534, 0.0233]
  at: [0.061, 0.5963]
  yaw_deg: -62.0
- id: o6
  name: bag
  color: brown
  material: plastic
  shape: bag
  size: [0.1344, 0.0486, 0.0904]
  at: [-0.1822, 0.6546]
  yaw_deg: 14.1
