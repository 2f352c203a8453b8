surface: ground
objects:
- id: o1
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0659, 0.0659, 0.0953]
  at: [0.0342, 0.6653]
  yaw_deg: 36.5
- id: o2
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0599, 0.0599, 0.063]
  at: [0.1994, 0.5862]
  yaw_deg: -46.9
- id: o3
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0496, 0.0496, 0.0818]
  at: [0.1376, 0.8136]
  yaw_deg: 33.4
- id: o4
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0599, 0.0599, 0.131]
  at: [-0.0809, 0.7457]
  yaw_deg: -55.7
- id: o5
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0642, 0.0642, 0.0564]
  at: [-0.2717, 0.7031]
  yaw_deg: -45.1
- id: o6
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0557, 0.0557, 0.0525]
  at: [-0.1986, 0.564]
  yaw_deg: 28.3
- id: o7
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1868, 0.0525, 0.0304]
  at: [0.2853, 0.8142]
  yaw_deg: 62.7
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0543, 0.0543, 0.0633]
  at: [0.0733, 0.9152]
  yaw_deg: 75.8
