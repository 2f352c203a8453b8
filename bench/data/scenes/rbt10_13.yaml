surface: ground
objects:
- id: o1
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0473, 0.0473, 0.0923]
  at: [0.0463, 0.8581]
  yaw_deg: 50.8
- id: o2
  name: cup
  color: blue
  material: ceramic
  shape: cylinder
  size: [0.0504, 0.0504, 0.0718]
  at: [0.1602, 0.8851]
  yaw_deg: -73.0
- id: o3
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0622, 0.0622, 0.0841]
  at: [0.145, 0.6973]
  yaw_deg: -61.9
- id: o4
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1837, 0.0585, 0.0353]
  at: [-0.2846, 0.5301]
  yaw_deg: -71.8
- id: o5
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1384, 0.1649, 0.0846]
  at: [-0.2171, 0.802]
  yaw_deg: -10.4
- id: o6
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0602, 0.0602, 0.0843]
  at: [-0.0412, 0.6729]
  yaw_deg: 32.4
- id: o7
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0407, 0.0407, 0.1811]
  at: [-0.0443, 0.8006]
  yaw_deg: -24.8
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0544, 0.0544, 0.0554]
  at: [0.2651, 0.813]
  yaw_deg: -89.7
- id: o9
  name: block
  color: black
  material: wood
  shape: cuboid
  size: [0.0605, 0.039, 0.058]
  at: [-0.1372, 0.5221]
  yaw_deg: 24.5
- id: o10
  name: bowl
  color: blue
  material: wood
  shape: bowl
  size: [0.1563, 0.1563, 0.0687]
  at: [0.0573, 0.5304]
  yaw_deg: 0.7
