surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0614, 0.0474, 0.0701]
  at: [0.0022, 0.7748]
  yaw_deg: -44.7
- id: o2
  name: bag
  color: brown
  material: paper
  shape: bag
  size: [0.1292, 0.0476, 0.0919]
  at: [-0.0084, 0.5506]
  yaw_deg: 76.2
- id: o3
  name: bucket
  color: gray
  material: plastic
  shape: cylinder
  size: [0.1279, 0.1279, 0.1454]
  at: [0.273, 0.7389]
  yaw_deg: 26.4
- id: o4
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0597, 0.0597, 0.0589]
  at: [-0.2362, 0.7241]
  yaw_deg: -72.6
