surface: ground
objects:
- id: o1
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0639, 0.0639, 0.0829]
  at: [0.0445, 0.7335]
  yaw_deg: 41.5
- id: o2
  name: box
  color: blue
  material: plastic
  shape: cuboid
  size: [0.1816, 0.1345, 0.0863]
  at: [-0.19, 0.8641]
  yaw_deg: 8.1
- id: o3
  name: bucket
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.1489, 0.1489, 0.1006]
  at: [0.11, 0.9137]
  yaw_deg: -55.6
- id: o4
  name: bag
  color: red
  material: plastic
  shape: bag
  size: [0.0938, 0.0542, 0.0773]
  at: [0.1897, 0.5466]
  yaw_deg: -80.8
- id: o5
  name: bag
  color: brown
  material: paper
  shape: bag
  size: [0.0902, 0.0534, 0.0637]
  at: [-0.1544, 0.5664]
  yaw_deg: 47.7
- id: o6
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0485, 0.0397, 0.0612]
  at: [-0.031, 0.6358]
  yaw_deg: -27.8
