surface: ground
objects:
- id: o1
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0558, 0.0324, 0.0719]
  at: [0.139, 0.5793]
  yaw_deg: 49.4
- id: o2
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0399, 0.0324, 0.0785]
  'on': o1
  yaw_deg: 49.4
- id: o3
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0308, 0.0324, 0.0716]
  'on': o2
  yaw_deg: 49.4
- id: o4
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.056, 0.0565, 0.0331]
  at: [0.0419, 0.8483]
  yaw_deg: -25.6
- id: o5
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0417, 0.0386, 0.0776]
  'on': o4
  yaw_deg: -25.6
- id: o6
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.1744, 0.1668, 0.0975]
  at: [0.2805, 0.9069]
  yaw_deg: 28.4
- id: o7
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0578, 0.0578, 0.018]
  'on': o6
  yaw_deg: 28.4
- id: o8
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0556, 0.0556, 0.0508]
  'on': o6
  yaw_deg: 28.4
- id: o9
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0609, 0.0609, 0.0543]
  at: [-0.0256, 0.5]
  yaw_deg: -79.9
- id: o10
  name: block
  color: blue
  material: wood
  shape: cuboid
  size: [0.0622, 0.0457, 0.0645]
  at: [-0.1974, 0.5368]
  yaw_deg: -70.5
- id: o11
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0548, 0.0548, 0.0671]
  at: [-0.0306, 0.8188]
  yaw_deg: 58.0
- id: o12
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.0984, 0.0589, 0.0704]
  at: [0.1677, 0.5112]
  yaw_deg: 56.1
- id: o13
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.053, 0.053, 0.0901]
  at: [0.1148, 0.9062]
  yaw_deg: 50.5
- id: o14
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0477, 0.0477, 0.1009]
  at: [0.1546, 0.6741]
  yaw_deg: 77.7
- id: o15
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0605, 0.0605, 0.0754]
  at: [-0.1603, 0.7598]
  yaw_deg: -18.8
- id: o16
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0576, 0.0576, 0.0908]
  at: [-0.0379, 0.6484]
  yaw_deg: 84.3
- id: o17
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.066, 0.066, 0.0157]
  at: [0.0478, 0.5774]
  yaw_deg: 5.0
- id: o18
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0462, 0.0462, 0.0876]
  at: [-0.2007, 0.6814]
  yaw_deg: 40.2
- id: o19
  name: block
  color: red
  material: plastic
  shape: arch
  size: [0.0741, 0.0402, 0.0501]
  at: [-0.0498, 0.7508]
  yaw_deg: -0.7
- id: o20
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0519, 0.0519, 0.1147]
  at: [-0.0889, 0.5488]
  yaw_deg: -74.6
