surface: ground
objects:
- id: o1
  name: block
  color: green
  material: plastic
  shape: cuboid
  size: [0.057, 0.037, 0.0422]
  at: [0.1376, 0.5557]
  yaw_deg: 75.3
- id: o2
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0412, 0.037, 0.0601]
  'on': o1
  yaw_deg: 75.3
- id: o3
  name: bowl
  color: pink
  material: ceramic
  shape: bowl
  size: [0.1695, 0.1695, 0.0695]
  at: [-0.1735, 0.6163]
  yaw_deg: -23.6
- id: o4
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0587, 0.0488, 0.0336]
  'on': o3
  yaw_deg: -23.6
- id: o5
  name: box
  color: white
  material: paper
  shape: rectangle
  size: [0.1843, 0.1756, 0.03]
  at: [-0.2793, 0.7981]
  yaw_deg: -36.5
- id: o6
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0528, 0.0528, 0.017]
  'on': o5
  yaw_deg: -36.5
- id: o7
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0497, 0.0497, 0.0784]
  at: [0.0296, 0.7145]
  yaw_deg: 87.6
- id: o8
  name: mug
  color: gray
  material: ceramic
  shape: cylinder
  size: [0.077, 0.0544, 0.0754]
  at: [0.0726, 0.8738]
  yaw_deg: 19.9
- id: o9
  name: block
  color: black
  material: wood
  shape: arch
  size: [0.0768, 0.0605, 0.0582]
  at: [-0.0806, 0.7459]
  yaw_deg: 89.7
- id: o10
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0473, 0.0473, 0.1648]
  at: [0.2724, 0.8379]
  yaw_deg: 23.9
- id: o11
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0643, 0.0643, 0.0945]
  at: [0.0188, 0.7829]
  yaw_deg: -69.5
- id: o12
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0523, 0.0555, 0.0755]
  at: [-0.0272, 0.5316]
  yaw_deg: -55.4
