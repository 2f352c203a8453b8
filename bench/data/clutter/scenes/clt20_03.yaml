surface: ground
objects:
- id: o1
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0584, 0.0575, 0.026]
  at: [-0.1263, 0.6805]
  yaw_deg: -54.9
- id: o2
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0539, 0.0575, 0.0579]
  'on': o1
  yaw_deg: -54.9
- id: o3
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.1998, 0.1283, 0.076]
  at: [0.0789, 0.755]
  yaw_deg: 4.2
- id: o4
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0638, 0.0638, 0.0527]
  'on': o3
  yaw_deg: 4.2
- id: o5
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0573, 0.0573, 0.0501]
  'on': o3
  yaw_deg: 4.2
- id: o6
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0523, 0.0523, 0.0585]
  at: [-0.1158, 0.7589]
  yaw_deg: 47.8
- id: o7
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0527, 0.0527, 0.0992]
  at: [0.2941, 0.6332]
  yaw_deg: -71.7
- id: o8
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.03, 0.0571, 0.0655]
  at: [-0.1255, 0.8617]
  yaw_deg: -36.7
- id: o9
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0534, 0.0534, 0.0195]
  at: [0.1343, 0.8774]
  yaw_deg: 24.8
- id: o10
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0584, 0.0584, 0.0583]
  at: [0.2919, 0.8189]
  yaw_deg: 44.9
- id: o11
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0599, 0.0599, 0.0994]
  at: [0.2367, 0.752]
  yaw_deg: 18.6
- id: o12
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0583, 0.0583, 0.0527]
  at: [-0.1711, 0.5872]
  yaw_deg: -38.9
- id: o13
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.063, 0.063, 0.0828]
  at: [-0.0715, 0.5742]
  yaw_deg: -37.8
- id: o14
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0567, 0.0567, 0.0172]
  at: [0.2472, 0.5299]
  yaw_deg: -0.1
- id: o15
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0458, 0.0458, 0.0931]
  at: [-0.2812, 0.6886]
  yaw_deg: -68.5
- id: o16
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0519, 0.0519, 0.0904]
  at: [0.0228, 0.5186]
  yaw_deg: -45.6
- id: o17
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0601, 0.0601, 0.0734]
  at: [-0.0465, 0.9105]
  yaw_deg: 41.5
- id: o18
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0528, 0.0528, 0.0276]
  at: [-0.1547, 0.9178]
  yaw_deg: 79.0
- id: o19
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0698, 0.0698, 0.0158]
  at: [0.2953, 0.919]
  yaw_deg: 16.7
- id: o20
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0518, 0.0518, 0.0571]
  at: [0.1812, 0.5634]
  yaw_deg: -25.4
