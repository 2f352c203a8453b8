surface: ground
objects:
- id: o1
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0537, 0.0488, 0.0421]
  at: [0.0838, 0.7162]
  yaw_deg: 77.3
- id: o2
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.033, 0.0488, 0.0595]
  'on': o1
  yaw_deg: 77.3
- id: o3
  name: bowl
  color: red
  material: metal
  shape: bowl
  size: [0.1431, 0.1431, 0.046]
  at: [-0.0791, 0.8041]
  yaw_deg: 31.9
- id: o4
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0667, 0.0667, 0.0283]
  'on': o3
  yaw_deg: 31.9
- id: o5
  name: bottle
  color: green
  material: glass
  shape: cylinder
  size: [0.0499, 0.0499, 0.1831]
  at: [0.0359, 0.7689]
  yaw_deg: -15.3
- id: o6
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0437, 0.0437, 0.1812]
  at: [0.1216, 0.6514]
  yaw_deg: 73.9
- id: o7
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0566, 0.0566, 0.1721]
  at: [0.1367, 0.5579]
  yaw_deg: -35.0
- id: o8
  name: bag
  color: brown
  material: plastic
  shape: rectangle
  size: [0.13, 0.0483, 0.0227]
  at: [-0.2558, 0.5194]
  yaw_deg: 34.7
- id: o9
  name: mug
  color: red
  material: metal
  shape: cylinder
  size: [0.078, 0.0592, 0.0745]
  at: [0.0937, 0.9038]
  yaw_deg: -1.5
- id: o10
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0507, 0.0507, 0.1328]
  at: [0.2346, 0.6029]
  yaw_deg: 80.3
- id: o11
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0608, 0.0608, 0.0595]
  at: [-0.047, 0.5597]
  yaw_deg: -20.1
- id: o12
  name: block
  color: black
  material: foam
  shape: circular
  size: [0.037, 0.037, 0.0241]
  at: [-0.2607, 0.5958]
  yaw_deg: 19.3
