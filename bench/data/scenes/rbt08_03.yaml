surface: ground
objects:
- id: o1
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0574, 0.0574, 0.0974]
  at: [-0.2986, 0.8575]
  yaw_deg: -87.0
- id: o2
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1569, 0.1141, 0.0663]
  at: [0.0752, 0.5647]
  yaw_deg: 66.2
- id: o3
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1811, 0.165, 0.0842]
  at: [-0.1768, 0.6876]
  yaw_deg: -82.6
- id: o4
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0636, 0.0636, 0.0563]
  at: [-0.1315, 0.8901]
  yaw_deg: -18.7
- id: o5
  name: bottle
  color: white
  material: glass
  shape: cylinder
  size: [0.0426, 0.0426, 0.1517]
  at: [-0.1741, 0.5061]
  yaw_deg: 27.4
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0654, 0.0654, 0.0555]
  at: [0.2897, 0.5114]
  yaw_deg: -62.1
- id: o7
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1629, 0.0551, 0.0326]
  at: [0.1309, 0.8458]
  yaw_deg: 20.1
- id: o8
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0613, 0.0613, 0.0617]
  at: [0.2952, 0.7988]
  yaw_deg: 63.2
