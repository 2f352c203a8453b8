surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: foam
  shape: circular
  size: [0.0435, 0.0435, 0.0246]
  at: [0.2981, 0.7306]
  yaw_deg: -7.2
- id: o2
  name: mug
  color: white
  material: metal
  shape: cylinder
  size: [0.0833, 0.056, 0.0865]
  at: [0.1718, 0.853]
  yaw_deg: 34.7
- id: o3
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.0979, 0.0578, 0.0865]
  at: [0.2018, 0.6309]
  yaw_deg: 59.7
- id: o4
  name: bowl
  color: green
  material: wood
  shape: bowl
  size: [0.1776, 0.1776, 0.0654]
  at: [0.0088, 0.7049]
  yaw_deg: 13.4
- id: o5
  name: mug
  color: black
  material: metal
  shape: cylinder
  size: [0.0706, 0.0604, 0.0788]
  at: [-0.0999, 0.8952]
  yaw_deg: 55.8
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0568, 0.0568, 0.06]
  at: [0.0401, 0.5201]
  yaw_deg: 22.6
- id: o7
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0599, 0.0599, 0.0717]
  at: [-0.124, 0.5423]
  yaw_deg: -89.8
- id: o8
  name: bag
  color: white
  material: fabric
  shape: bag
  size: [0.1035, 0.0582, 0.0754]
  at: [-0.2825, 0.7253]
  yaw_deg: 40.4
- id: o9
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.063, 0.063, 0.0185]
  at: [-0.2465, 0.9026]
  yaw_deg: 54.4
- id: o10
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0561, 0.0503, 0.0573]
  at: [-0.2355, 0.5847]
  yaw_deg: 69.1
