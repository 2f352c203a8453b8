surface: ground
objects:
- id: o1
  name: cup
  color: red
  material: paper
  shape: cylinder
  size: [0.0506, 0.0506, 0.0795]
  at: [0.2489, 0.5924]
  yaw_deg: -32.5
- id: o2
  name: block
  color: white
  material: plastic
  shape: cylinder
  size: [0.0587, 0.0587, 0.0755]
  at: [0.1311, 0.5805]
  yaw_deg: -38.8
- id: o3
  name: bowl
  color: green
  material: ceramic
  shape: bowl
  size: [0.1448, 0.1448, 0.0658]
  at: [0.065, 0.7847]
  yaw_deg: -43.3
- id: o4
  name: bucket
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.1258, 0.1258, 0.1182]
  at: [-0.0943, 0.6434]
  yaw_deg: 22.1
- id: o5
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0558, 0.0558, 0.067]
  at: [0.2961, 0.7845]
  yaw_deg: 46.5
- id: o6
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0589, 0.0589, 0.0534]
  at: [-0.0323, 0.9158]
  yaw_deg: -44.1
- id: o7
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0575, 0.0575, 0.0599]
  at: [-0.2073, 0.7636]
  yaw_deg: -65.9
- id: o8
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0585, 0.0585, 0.0257]
  at: [-0.2466, 0.5589]
  yaw_deg: -28.8
- id: o9
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0592, 0.0592, 0.0177]
  at: [0.2236, 0.8882]
  yaw_deg: 50.6
- id: o10
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0632, 0.0632, 0.0527]
  at: [-0.2694, 0.9183]
  yaw_deg: -0.2
