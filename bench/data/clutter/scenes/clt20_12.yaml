surface: ground
objects:
- id: o1
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0319, 0.0338, 0.0312]
  at: [0.1749, 0.6027]
  yaw_deg: 79.6
- id: o2
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0319, 0.0338, 0.076]
  'on': o1
  yaw_deg: 79.6
- id: o3
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0319, 0.0338, 0.0633]
  'on': o2
  yaw_deg: 79.6
- id: o4
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0633, 0.0397, 0.0288]
  at: [-0.2075, 0.6133]
  yaw_deg: -5.7
- id: o5
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.0633, 0.0397, 0.0603]
  'on': o4
  yaw_deg: -5.7
- id: o6
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0593, 0.0397, 0.0568]
  'on': o5
  yaw_deg: -5.7
- id: o7
  name: bowl
  color: red
  material: plastic
  shape: bowl
  size: [0.1358, 0.1358, 0.0531]
  at: [-0.133, 0.7046]
  yaw_deg: 69.2
- id: o8
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0582, 0.0582, 0.0566]
  'on': o7
  yaw_deg: 69.2
- id: o9
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0527, 0.0527, 0.0472]
  at: [-0.2357, 0.5267]
  yaw_deg: 3.7
- id: o10
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0571, 0.0571, 0.0545]
  at: [-0.297, 0.7757]
  yaw_deg: -18.1
- id: o11
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1554, 0.0454, 0.0343]
  at: [0.2647, 0.7565]
  yaw_deg: -33.1
- id: o12
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0605, 0.0605, 0.0564]
  at: [-0.0335, 0.8304]
  yaw_deg: -36.8
- id: o13
  name: cup
  color: red
  material: glass
  shape: cylinder
  size: [0.0568, 0.0568, 0.067]
  at: [0.2462, 0.8654]
  yaw_deg: 79.6
- id: o14
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0472, 0.0472, 0.064]
  at: [-0.0189, 0.6559]
  yaw_deg: 32.1
- id: o15
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.051, 0.051, 0.097]
  at: [0.1751, 0.6668]
  yaw_deg: -3.2
- id: o16
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0529, 0.0529, 0.0242]
  at: [0.07, 0.5529]
  yaw_deg: -2.9
- id: o17
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0688, 0.0688, 0.0217]
  at: [0.2701, 0.5013]
  yaw_deg: -8.0
- id: o18
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0333, 0.0493, 0.0353]
  at: [0.2758, 0.6185]
  yaw_deg: 85.1
- id: o19
  name: bag
  color: red
  material: paper
  shape: bag
  size: [0.1202, 0.0513, 0.0664]
  at: [0.0297, 0.9133]
  yaw_deg: -10.4
- id: o20
  name: mug
  color: red
  material: plastic
  shape: cylinder
  size: [0.0803, 0.0507, 0.0691]
  at: [0.105, 0.637]
  yaw_deg: -75.6
