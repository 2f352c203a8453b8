surface: ground
objects:
- id: o1
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0565, 0.0565, 0.0474]
  at: [0.1327, 0.558]
  yaw_deg: 47.3
- id: o2
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0691, 0.0691, 0.0176]
  at: [0.0078, 0.5559]
  yaw_deg: 71.3
- id: o3
  name: bowl
  color: black
  material: plastic
  shape: bowl
  size: [0.13, 0.13, 0.0755]
  at: [-0.004, 0.8029]
  yaw_deg: 20.7
- id: o4
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0456, 0.0456, 0.1866]
  at: [0.1439, 0.8699]
  yaw_deg: 58.8
- id: o5
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0521, 0.0521, 0.1146]
  at: [-0.2906, 0.5551]
  yaw_deg: 64.0
- id: o6
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0495, 0.0495, 0.1203]
  at: [-0.2565, 0.6968]
  yaw_deg: -30.9
- id: o7
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0585, 0.0585, 0.0957]
  at: [0.2597, 0.851]
  yaw_deg: -83.3
- id: o8
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.053, 0.053, 0.0727]
  at: [-0.1426, 0.5353]
  yaw_deg: 48.5
- id: o9
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1487, 0.0428, 0.0339]
  at: [0.207, 0.675]
  yaw_deg: -20.5
- id: o10
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.057, 0.057, 0.063]
  at: [-0.2558, 0.8475]
  yaw_deg: 20.8
