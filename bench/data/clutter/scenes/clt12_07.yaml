surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0623, 0.0485, 0.0509]
  at: [-0.2413, 0.904]
  yaw_deg: -18.2
- id: o2
  name: block
  color: yellow
  material: wood
  shape: cuboid
  size: [0.0337, 0.037, 0.0569]
  'on': o1
  yaw_deg: -18.2
- id: o3
  name: box
  color: white
  material: wood
  shape: cuboid
  size: [0.1672, 0.1534, 0.0947]
  at: [0.2843, 0.826]
  yaw_deg: 24.9
- id: o4
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.065, 0.065, 0.0548]
  'on': o3
  yaw_deg: 24.9
- id: o5
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0312, 0.0621, 0.0436]
  'on': o3
  yaw_deg: 24.9
- id: o6
  name: cup
  color: white
  material: paper
  shape: cylinder
  size: [0.06, 0.06, 0.0646]
  at: [0.0145, 0.847]
  yaw_deg: 9.1
- id: o7
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0649, 0.0649, 0.0531]
  at: [-0.0858, 0.5449]
  yaw_deg: -7.3
- id: o8
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0844, 0.06, 0.0771]
  at: [-0.1047, 0.891]
  yaw_deg: -49.4
- id: o9
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0578, 0.0578, 0.0577]
  at: [-0.2042, 0.5129]
  yaw_deg: -29.0
- id: o10
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0583, 0.0583, 0.0498]
  at: [-0.0278, 0.7709]
  yaw_deg: -78.4
- id: o11
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.076, 0.0584, 0.0809]
  at: [0.2234, 0.6552]
  yaw_deg: 63.6
- id: o12
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0785, 0.0609, 0.0876]
  at: [-0.2086, 0.8048]
  yaw_deg: -79.9
