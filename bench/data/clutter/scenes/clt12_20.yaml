surface: ground
objects:
- id: o1
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0374, 0.0455, 0.0344]
  at: [-0.2425, 0.5704]
  yaw_deg: -21.3
- id: o2
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.033, 0.0306, 0.0607]
  'on': o1
  yaw_deg: -21.3
- id: o3
  name: bowl
  color: green
  material: plastic
  shape: bowl
  size: [0.1787, 0.1787, 0.0744]
  at: [0.0837, 0.7579]
  yaw_deg: 71.0
- id: o4
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0613, 0.0613, 0.0182]
  'on': o3
  yaw_deg: 71.0
- id: o5
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.2111, 0.1337, 0.0671]
  at: [-0.1578, 0.7053]
  yaw_deg: 76.2
- id: o6
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0557, 0.0557, 0.0612]
  'on': o5
  yaw_deg: 76.2
- id: o7
  name: block
  color: brown
  material: plastic
  shape: rectangle
  size: [0.0434, 0.0553, 0.0169]
  'on': o5
  yaw_deg: 76.2
- id: o8
  name: cup
  color: pink
  material: paper
  shape: cylinder
  size: [0.0523, 0.0523, 0.0639]
  at: [0.2665, 0.6389]
  yaw_deg: 87.5
- id: o9
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0674, 0.0674, 0.0239]
  at: [0.2943, 0.5178]
  yaw_deg: -70.2
- id: o10
  name: block
  color: white
  material: foam
  shape: cuboid
  size: [0.0608, 0.0597, 0.0463]
  at: [0.193, 0.6118]
  yaw_deg: 43.9
- id: o11
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0603, 0.0603, 0.0505]
  at: [-0.0419, 0.5293]
  yaw_deg: 86.0
- id: o12
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0597, 0.0597, 0.0908]
  at: [-0.2553, 0.8478]
  yaw_deg: 83.4
