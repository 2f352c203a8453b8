surface: ground
objects:
- id: o1
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0375, 0.0326, 0.0452]
  at: [0.1622, 0.6158]
  yaw_deg: -62.5
- id: o2
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0331, 0.0326, 0.0631]
  'on': o1
  yaw_deg: -62.5
- id: o3
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0537, 0.0409, 0.0758]
  at: [0.1999, 0.7991]
  yaw_deg: 15.5
- id: o4
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0537, 0.0409, 0.0785]
  'on': o3
  yaw_deg: 15.5
- id: o5
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0516, 0.0391, 0.0474]
  'on': o4
  yaw_deg: 15.5
- id: o6
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1646, 0.1464, 0.0767]
  at: [-0.2742, 0.898]
  yaw_deg: 1.9
- id: o7
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0573, 0.0573, 0.0546]
  'on': o6
  yaw_deg: 1.9
- id: o8
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0528, 0.0528, 0.0627]
  at: [0.0662, 0.8621]
  yaw_deg: 46.4
- id: o9
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0532, 0.0532, 0.0644]
  at: [0.199, 0.7194]
  yaw_deg: -49.2
- id: o10
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1878, 0.0467, 0.036]
  at: [-0.231, 0.6836]
  yaw_deg: 84.6
- id: o11
  name: bag
  color: black
  material: paper
  shape: bag
  size: [0.1284, 0.0468, 0.0672]
  at: [-0.0403, 0.8564]
  yaw_deg: -79.1
- id: o12
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0647, 0.0647, 0.0721]
  at: [0.2624, 0.8713]
  yaw_deg: -45.7
