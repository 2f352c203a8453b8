surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0614, 0.0498, 0.0643]
  at: [0.0846, 0.6846]
  yaw_deg: 40.4
- id: o2
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0569, 0.0498, 0.0457]
  'on': o1
  yaw_deg: 40.4
- id: o3
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0567, 0.0387, 0.0501]
  'on': o2
  yaw_deg: 40.4
- id: o4
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0336, 0.0416, 0.0691]
  at: [-0.032, 0.5346]
  yaw_deg: -27.3
- id: o5
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0329, 0.0416, 0.0707]
  'on': o4
  yaw_deg: -27.3
- id: o6
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.2063, 0.141, 0.0989]
  at: [0.2908, 0.5772]
  yaw_deg: -13.2
- id: o7
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0638, 0.0517, 0.0744]
  'on': o6
  yaw_deg: -13.2
- id: o8
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0617, 0.0617, 0.0151]
  'on': o6
  yaw_deg: -13.2
- id: o9
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1453, 0.1588, 0.0856]
  at: [-0.1111, 0.6461]
  yaw_deg: -58.9
- id: o10
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0614, 0.0614, 0.0633]
  'on': o9
  yaw_deg: -58.9
- id: o11
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0595, 0.0622, 0.0278]
  'on': o9
  yaw_deg: -58.9
- id: o12
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0489, 0.0489, 0.1237]
  at: [0.1854, 0.6994]
  yaw_deg: 2.9
- id: o13
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0618, 0.0618, 0.0646]
  at: [0.0384, 0.6156]
  yaw_deg: -8.5
- id: o14
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1587, 0.0442, 0.0307]
  at: [-0.2889, 0.6528]
  yaw_deg: 77.1
- id: o15
  name: bag
  color: black
  material: plastic
  shape: bag
  size: [0.0812, 0.0568, 0.0933]
  at: [0.1111, 0.5446]
  yaw_deg: 63.7
- id: o16
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0552, 0.0552, 0.0544]
  at: [-0.2449, 0.8432]
  yaw_deg: 22.7
