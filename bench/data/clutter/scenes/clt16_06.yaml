surface: ground
objects:
- id: o1
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0384, 0.0485, 0.0286]
  at: [0.2885, 0.8831]
  yaw_deg: 52.8
- id: o2
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0384, 0.0485, 0.0359]
  'on': o1
  yaw_deg: 52.8
- id: o3
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0384, 0.0319, 0.0539]
  'on': o2
  yaw_deg: 52.8
- id: o4
  name: block
  color: yellow
  material: wood
  shape: cuboid
  size: [0.0375, 0.0511, 0.0799]
  at: [0.0077, 0.8751]
  yaw_deg: -84.6
- id: o5
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0375, 0.0389, 0.067]
  'on': o4
  yaw_deg: -84.6
- id: o6
  name: box
  color: blue
  material: wood
  shape: cuboid
  size: [0.188, 0.1367, 0.0997]
  at: [-0.1511, 0.5693]
  yaw_deg: 8.8
- id: o7
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0575, 0.0575, 0.0294]
  'on': o6
  yaw_deg: 8.8
- id: o8
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0546, 0.0546, 0.1466]
  at: [-0.1967, 0.8561]
  yaw_deg: 2.7
- id: o9
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1475, 0.0419, 0.0314]
  at: [-0.1796, 0.7131]
  yaw_deg: -37.9
- id: o10
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0514, 0.0514, 0.0827]
  at: [0.2287, 0.8339]
  yaw_deg: -87.3
- id: o11
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0604, 0.0604, 0.0961]
  at: [0.0669, 0.5848]
  yaw_deg: 29.6
- id: o12
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0583, 0.0583, 0.0881]
  at: [-0.2763, 0.9173]
  yaw_deg: 82.5
- id: o13
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.056, 0.0451, 0.0739]
  at: [0.2786, 0.7855]
  yaw_deg: -54.8
- id: o14
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0662, 0.0662, 0.03]
  at: [0.1324, 0.8128]
  yaw_deg: 86.9
- id: o15
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.059, 0.059, 0.0543]
  at: [0.1969, 0.6599]
  yaw_deg: -53.2
- id: o16
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0651, 0.0651, 0.0962]
  at: [0.1571, 0.5291]
  yaw_deg: -80.7
