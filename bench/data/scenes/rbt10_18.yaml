surface: ground
objects:
- id: o1
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0631, 0.0631, 0.0666]
  at: [0.0904, 0.7739]
  yaw_deg: 21.4
- id: o2
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0516, 0.0516, 0.0627]
  at: [-0.0434, 0.7994]
  yaw_deg: -68.5
- id: o3
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0307, 0.0433, 0.0734]
  at: [-0.2999, 0.5268]
  yaw_deg: 71.8
- id: o4
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0519, 0.0519, 0.1863]
  at: [-0.0177, 0.6897]
  yaw_deg: 68.6
- id: o5
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1514, 0.1605, 0.0696]
  at: [-0.2302, 0.8368]
  yaw_deg: -17.6
- id: o6
  name: box
  color: red
  material: wood
  shape: rectangle
  size: [0.1436, 0.1505, 0.0314]
  at: [0.2058, 0.6083]
  yaw_deg: -69.3
- id: o7
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0572, 0.0572, 0.0909]
  at: [0.0816, 0.9029]
  yaw_deg: -87.6
- id: o8
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.063, 0.063, 0.0576]
  at: [-0.2608, 0.6438]
  yaw_deg: -61.2
- id: o9
  name: bag
  color: black
  material: plastic
  shape: rectangle
  size: [0.1495, 0.0545, 0.0199]
  at: [-0.0301, 0.558]
  yaw_deg: -35.2
- id: o10
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0578, 0.0578, 0.0509]
  at: [0.2845, 0.8243]
  yaw_deg: 32.3
