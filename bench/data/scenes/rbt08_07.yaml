surface: ground
objects:
- id: o1
  name: cup
  color: red
  material: plastic
  shape: cylinder
  size: [0.0635, 0.0635, 0.0687]
  at: [-0.2306, 0.7709]
  yaw_deg: -77.6
- id: o2
  name: bag
  color: black
  material: paper
  shape: rectangle
  size: [0.1071, 0.0461, 0.0152]
  at: [0.0181, 0.5915]
  yaw_deg: -20.7
- id: o3
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0601, 0.0601, 0.0213]
  at: [-0.1451, 0.6751]
  yaw_deg: -10.2
- id: o4
  name: mug
  color: gray
  material: plastic
  shape: cylinder
  size: [0.0781, 0.0583, 0.0822]
  at: [0.053, 0.7962]
  yaw_deg: 76.5
- id: o5
  name: bottle
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0576, 0.0576, 0.1275]
  at: [0.2939, 0.8434]
  yaw_deg: 72.5
- id: o6
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0602, 0.0602, 0.0855]
  at: [0.2099, 0.6022]
  yaw_deg: -34.3
- id: o7
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0637, 0.0637, 0.0521]
  at: [0.2982, 0.5145]
  yaw_deg: 65.8
- id: o8
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0503, 0.0503, 0.0824]
  at: [-0.0687, 0.8222]
  yaw_deg: 8.6
