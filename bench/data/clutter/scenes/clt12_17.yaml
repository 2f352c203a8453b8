surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.061, 0.0581, 0.0754]
  at: [-0.2438, 0.5251]
  yaw_deg: 22.6
- id: o2
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.061, 0.0581, 0.0656]
  'on': o1
  yaw_deg: 22.6
- id: o3
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.046, 0.0457, 0.0741]
  'on': o2
  yaw_deg: 22.6
- id: o4
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.0592, 0.0351, 0.0728]
  at: [-0.0044, 0.6732]
  yaw_deg: 14.9
- id: o5
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0592, 0.0351, 0.0633]
  'on': o4
  yaw_deg: 14.9
- id: o6
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.047, 0.0351, 0.0286]
  'on': o5
  yaw_deg: 14.9
- id: o7
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1874, 0.1058, 0.0609]
  at: [0.0888, 0.8657]
  yaw_deg: 71.5
- id: o8
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0603, 0.0634, 0.0748]
  'on': o7
  yaw_deg: 71.5
- id: o9
  name: block
  color: yellow
  material: wood
  shape: cuboid
  size: [0.0472, 0.042, 0.0359]
  'on': o7
  yaw_deg: 71.5
- id: o10
  name: box
  color: brown
  material: paper
  shape: rectangle
  size: [0.1607, 0.1143, 0.0235]
  at: [-0.1012, 0.8585]
  yaw_deg: 61.5
- id: o11
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.054, 0.054, 0.0264]
  'on': o10
  yaw_deg: 61.5
- id: o12
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0573, 0.0573, 0.0617]
  'on': o10
  yaw_deg: 61.5
