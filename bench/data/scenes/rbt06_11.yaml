surface: ground
objects:
- id: o1
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0571, 0.0571, 0.0996]
  at: [0.0676, 0.9088]
  yaw_deg: 89.5
- id: o2
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0464, 0.0464, 0.0756]
  at: [-0.2915, 0.5986]
  yaw_deg: -41.1
- id: o3
  name: bucket
  color: silver
  material: plastic
  shape: cylinder
  size: [0.1735, 0.1735, 0.092]
  at: [-0.0838, 0.6112]
  yaw_deg: -48.7
- id: o4
  name: bag
  color: white
  material: plastic
  shape: bag
  size: [0.1185, 0.0502, 0.0819]
  at: [0.2497, 0.7844]
  yaw_deg: 86.7
- id: o5
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1378, 0.0528, 0.031]
  at: [0.1346, 0.6948]
  yaw_deg: -54.2
- id: o6
  name: box
  color: red
  material: plastic
  shape: rectangle
  size: [0.1524, 0.1149, 0.0305]
  at: [-0.2248, 0.8508]
  yaw_deg: -17.0
