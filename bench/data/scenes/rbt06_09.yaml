surface: ground
objects:
- id: o1
  name: bucket
  color: orange
  material: metal
  shape: cylinder
  size: [0.1542, 0.1542, 0.134]
  at: [0.1778, 0.5793]
  yaw_deg: -15.4
- id: o2
  name: mug
  color: blue
  material: metal
  shape: cylinder
  size: [0.0693, 0.06, 0.0738]
  at: [-0.2225, 0.5324]
  yaw_deg: -44.0
- id: o3
  name: bowl
  color: white
  material: wood
  shape: bowl
  size: [0.148, 0.148, 0.0697]
  at: [0.0502, 0.9107]
  yaw_deg: -21.2
- id: o4
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0659, 0.0659, 0.061]
  at: [0.0038, 0.5736]
  yaw_deg: 31.2
- id: o5
  name: bag
  color: brown
  material: fabric
  shape: bag
  size: [0.1291, 0.0527, 0.0734]
  at: [-0.2318, 0.6673]
  yaw_deg: 4.4
- id: o6
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0559, 0.0559, 0.0737]
  at: [-0.1351, 0.8051]
  yaw_deg: -55.7
