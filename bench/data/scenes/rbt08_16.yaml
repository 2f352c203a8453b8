surface: ground
objects:
- id: o1
  name: mug
  color: white
  material: plastic
  shape: cylinder
  size: [0.069, 0.058, 0.0784]
  at: [-0.281, 0.5226]
  yaw_deg: -1.4
- id: o2
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0639, 0.0639, 0.0558]
  at: [0.0493, 0.6603]
  yaw_deg: 72.6
- id: o3
  name: bottle
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0573, 0.0573, 0.1843]
  at: [0.2096, 0.8687]
  yaw_deg: -27.6
- id: o4
  name: block
  color: purple
  material: foam
  shape: cylinder
  size: [0.0441, 0.0441, 0.0406]
  at: [0.2686, 0.7563]
  yaw_deg: -56.5
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0602, 0.0602, 0.0606]
  at: [-0.0334, 0.8887]
  yaw_deg: 86.3
- id: o6
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.069, 0.069, 0.0154]
  at: [0.2736, 0.5876]
  yaw_deg: -29.1
- id: o7
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1485, 0.0514, 0.0325]
  at: [-0.1705, 0.7093]
  yaw_deg: 65.1
- id: o8
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0307, 0.038, 0.0626]
  at: [-0.2591, 0.814]
  yaw_deg: -11.6
