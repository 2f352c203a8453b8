surface: ground
objects:
- id: o1
  name: bag
  color: brown
  material: plastic
  shape: rectangle
  size: [0.0841, 0.058, 0.0159]
  at: [0.156, 0.665]
  yaw_deg: -81.7
- id: o2
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0682, 0.0682, 0.0199]
  at: [0.2701, 0.8229]
  yaw_deg: 75.8
- id: o3
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.074, 0.0609, 0.0862]
  at: [0.255, 0.5377]
  yaw_deg: -50.4
- id: o4
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0558, 0.0558, 0.0628]
  at: [0.0331, 0.6407]
  yaw_deg: 39.5
- id: o5
  name: bowl
  color: black
  material: ceramic
  shape: bowl
  size: [0.1437, 0.1437, 0.0648]
  at: [-0.0109, 0.8493]
  yaw_deg: -67.3
- id: o6
  name: bucket
  color: blue
  material: metal
  shape: cylinder
  size: [0.1422, 0.1422, 0.1058]
  at: [-0.179, 0.691]
  yaw_deg: 70.7
- id: o7
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0504, 0.0504, 0.116]
  at: [0.2871, 0.6935]
  yaw_deg: -28.0
- id: o8
  name: cup
  color: blue
  material: paper
  shape: cylinder
  size: [0.0553, 0.0553, 0.0611]
  at: [-0.0761, 0.5099]
  yaw_deg: 9.6
