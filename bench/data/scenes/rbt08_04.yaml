surface: ground
objects:
- id: o1
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0614, 0.0614, 0.094]
  at: [0.2788, 0.9182]
  yaw_deg: 82.1
- id: o2
  name: box
  color: brown
  material: plastic
  shape: rectangle
  size: [0.1745, 0.1554, 0.0293]
  at: [0.1031, 0.7992]
  yaw_deg: -25.2
- id: o3
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.1172, 0.0581, 0.1069]
  at: [-0.2154, 0.7661]
  yaw_deg: -41.1
- id: o4
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0545, 0.0545, 0.0577]
  at: [0.2805, 0.7425]
  yaw_deg: -24.7
- id: o5
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0624, 0.0624, 0.0912]
  at: [-0.0673, 0.9051]
  yaw_deg: -70.6
- id: o6
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0492, 0.0492, 0.0643]
  at: [0.296, 0.5758]
  yaw_deg: -50.1
- id: o7
  name: bucket
  color: red
  material: metal
  shape: cylinder
  size: [0.1209, 0.1209, 0.0933]
  at: [-0.0962, 0.5405]
  yaw_deg: 37.8
- id: o8
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0576, 0.0576, 0.0804]
  at: [-0.2813, 0.5904]
  yaw_deg: 67.2
