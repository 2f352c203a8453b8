surface: ground
objects:
- id: o1
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0595, 0.0595, 0.0514]
  at: [-0.1257, 0.5752]
  yaw_deg: -51.3
- id: o2
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0536, 0.0536, 0.0919]
  at: [0.0077, 0.7552]
  yaw_deg: -2.5
- id: o3
  name: bowl
  color: green
  material: wood
  shape: bowl
  size: [0.1703, 0.1703, 0.075]
  at: [0.1552, 0.6401]
  yaw_deg: -23.1
- id: o4
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0503, 0.0503, 0.0706]
  at: [-0.1683, 0.8642]
  yaw_deg: 8.6
- id: o5
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0607, 0.0486, 0.0393]
  at: [-0.2743, 0.5744]
  yaw_deg: -79.0
- id: o6
  name: bucket
  color: red
  material: metal
  shape: cylinder
  size: [0.1617, 0.1617, 0.1175]
  at: [0.2703, 0.8741]
  yaw_deg: 42.9
- id: o7
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0625, 0.0625, 0.076]
  at: [-0.2843, 0.8849]
  yaw_deg: -2.8
- id: o8
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1542, 0.0422, 0.0336]
  at: [-0.0184, 0.9164]
  yaw_deg: -22.8
- id: o9
  name: mug
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0729, 0.0576, 0.0665]
  at: [-0.1146, 0.7222]
  yaw_deg: -56.6
- id: o10
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0587, 0.0587, 0.077]
  at: [-0.2485, 0.7495]
  yaw_deg: 5.4
