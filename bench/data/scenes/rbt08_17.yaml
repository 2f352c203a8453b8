surface: ground
objects:
- id: o1
  name: bowl
  color: green
  material: plastic
  shape: bowl
  size: [0.1339, 0.1339, 0.0541]
  at: [-0.2498, 0.7783]
  yaw_deg: 53.0
- id: o2
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0599, 0.0599, 0.0835]
  at: [0.2119, 0.8638]
  yaw_deg: 16.6
- id: o3
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0422, 0.0422, 0.1706]
  at: [-0.0437, 0.5222]
  yaw_deg: -1.2
- id: o4
  name: box
  color: red
  material: plastic
  shape: cuboid
  size: [0.179, 0.1196, 0.0885]
  at: [0.0802, 0.6981]
  yaw_deg: 49.1
- id: o5
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0616, 0.0616, 0.0556]
  at: [0.2837, 0.7553]
  yaw_deg: -41.3
- id: o6
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0645, 0.0645, 0.0642]
  at: [-0.1224, 0.8757]
  yaw_deg: 34.3
- id: o7
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0568, 0.0568, 0.0806]
  at: [0.2353, 0.6441]
  yaw_deg: 81.4
- id: o8
  name: cup
  color: yellow
  material: paper
  shape: cylinder
  size: [0.064, 0.064, 0.0666]
  at: [-0.2178, 0.5335]
  yaw_deg: -72.1
