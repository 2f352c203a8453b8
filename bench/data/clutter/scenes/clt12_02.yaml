surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0359, 0.0526, 0.0357]
  at: [-0.277, 0.7561]
  yaw_deg: -76.1
- id: o2
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0359, 0.0369, 0.0283]
  'on': o1
  yaw_deg: -76.1
- id: o3
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0359, 0.0369, 0.0731]
  'on': o2
  yaw_deg: -76.1
- id: o4
  name: bowl
  color: pink
  material: plastic
  shape: bowl
  size: [0.1556, 0.1556, 0.0684]
  at: [-0.1734, 0.8767]
  yaw_deg: 15.6
- id: o5
  name: block
  color: green
  material: plastic
  shape: cuboid
  size: [0.0319, 0.056, 0.0664]
  'on': o4
  yaw_deg: 15.6
- id: o6
  name: cup
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0624, 0.0624, 0.0772]
  at: [0.2909, 0.6544]
  yaw_deg: 84.9
- id: o7
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0541, 0.0541, 0.0278]
  at: [-0.2284, 0.6165]
  yaw_deg: -81.9
- id: o8
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1463, 0.0482, 0.0288]
  at: [0.0141, 0.5523]
  yaw_deg: 4.8
- id: o9
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0508, 0.0508, 0.0581]
  at: [0.1053, 0.6713]
  yaw_deg: -13.4
- id: o10
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1668, 0.0454, 0.0288]
  at: [-0.1387, 0.5801]
  yaw_deg: 80.1
- id: o11
  name: block
  color: yellow
  material: foam
  shape: arch
  size: [0.08, 0.0638, 0.0413]
  at: [-0.0475, 0.7795]
  yaw_deg: -44.4
- id: o12
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0585, 0.0585, 0.0991]
  at: [0.2208, 0.5364]
  yaw_deg: -22.6
