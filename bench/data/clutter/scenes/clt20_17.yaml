surface: ground
objects:
- id: o1
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0419, 0.0648, 0.0293]
  at: [-0.0105, 0.8845]
  yaw_deg: -46.2
- id: o2
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0367, 0.0599, 0.0701]
  'on': o1
  yaw_deg: -46.2
- id: o3
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0419, 0.0437, 0.0328]
  at: [0.0155, 0.5178]
  yaw_deg: -36.2
- id: o4
  name: block
  color: green
  material: plastic
  shape: cuboid
  size: [0.0419, 0.043, 0.0596]
  'on': o3
  yaw_deg: -36.2
- id: o5
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0419, 0.043, 0.046]
  'on': o4
  yaw_deg: -36.2
- id: o6
  name: box
  color: white
  material: plastic
  shape: cuboid
  size: [0.1468, 0.1776, 0.0749]
  at: [0.2585, 0.5684]
  yaw_deg: 55.4
- id: o7
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0543, 0.0543, 0.0476]
  'on': o6
  yaw_deg: 55.4
- id: o8
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0563, 0.0563, 0.0482]
  'on': o6
  yaw_deg: 55.4
- id: o9
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0633, 0.0633, 0.0159]
  at: [-0.0445, 0.608]
  yaw_deg: 12.5
- id: o10
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0589, 0.0589, 0.0468]
  at: [-0.2576, 0.5617]
  yaw_deg: -60.7
- id: o11
  name: cup
  color: yellow
  material: ceramic
  shape: cylinder
  size: [0.0576, 0.0576, 0.0686]
  at: [0.0783, 0.5979]
  yaw_deg: 33.3
- id: o12
  name: mug
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0705, 0.0583, 0.071]
  at: [-0.1252, 0.9086]
  yaw_deg: -27.8
- id: o13
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0556, 0.0556, 0.0598]
  at: [0.2365, 0.85]
  yaw_deg: 88.2
- id: o14
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0693, 0.0693, 0.0196]
  at: [0.1425, 0.7447]
  yaw_deg: -76.4
- id: o15
  name: bag
  color: blue
  material: plastic
  shape: bag
  size: [0.1054, 0.0519, 0.0991]
  at: [-0.117, 0.5675]
  yaw_deg: -57.8
- id: o16
  name: bag
  color: pink
  material: fabric
  shape: bag
  size: [0.1384, 0.0543, 0.1002]
  at: [0.2638, 0.7258]
  yaw_deg: -2.9
- id: o17
  name: tape
  color: black
  material: plastic
  shape: circular
  size: [0.0577, 0.0577, 0.0253]
  at: [-0.257, 0.7254]
  yaw_deg: 54.3
- id: o18
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0649, 0.0649, 0.0513]
  at: [-0.0301, 0.7312]
  yaw_deg: -83.3
- id: o19
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.1371, 0.061, 0.0645]
  at: [-0.2111, 0.8253]
  yaw_deg: -1.3
- id: o20
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0512, 0.0512, 0.0754]
  at: [0.0654, 0.8286]
  yaw_deg: -29.8
