surface: ground
objects:
- id: o1
  name: bucket
  color: orange
  material: metal
  shape: cylinder
  size: [0.1702, 0.1702, 0.1292]
  at: [-0.1032, 0.7474]
  yaw_deg: -23.7
- id: o2
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0622, 0.0622, 0.0544]
  at: [0.2836, 0.8927]
  yaw_deg: -3.2
- id: o3
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.069, 0.069, 0.0161]
  at: [0.1708, 0.8254]
  yaw_deg: -15.2
- id: o4
  name: cup
  color: yellow
  material: ceramic
  shape: cylinder
  size: [0.0541, 0.0541, 0.0689]
  at: [-0.1323, 0.54]
  yaw_deg: 80.9
- id: o5
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.055, 0.055, 0.0588]
  at: [-0.2465, 0.8786]
  yaw_deg: 3.0
- id: o6
  name: bowl
  color: white
  material: plastic
  shape: bowl
  size: [0.1702, 0.1702, 0.0715]
  at: [0.1435, 0.5091]
  yaw_deg: 81.9
- id: o7
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.05, 0.05, 0.1312]
  at: [0.2437, 0.6498]
  yaw_deg: 44.4
- id: o8
  name: bottle
  color: green
  material: glass
  shape: cylinder
  size: [0.0572, 0.0572, 0.157]
  at: [-0.257, 0.6505]
  yaw_deg: 77.8
