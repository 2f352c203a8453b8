surface: ground
objects:
- id: o1
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0569, 0.0569, 0.1254]
  at: [0.0759, 0.7876]
  yaw_deg: 31.4
- id: o2
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1849, 0.0518, 0.0308]
  at: [0.0395, 0.5937]
  yaw_deg: 85.7
- id: o3
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0568, 0.0568, 0.0784]
  at: [-0.2865, 0.8495]
  yaw_deg: 39.4
- id: o4
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0626, 0.0626, 0.0482]
  at: [0.2877, 0.5692]
  yaw_deg: 19.6
- id: o5
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0561, 0.0561, 0.1258]
  at: [-0.1232, 0.6072]
  yaw_deg: 79.1
- id: o6
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1765, 0.0459, 0.0359]
  at: [-0.1167, 0.9169]
  yaw_deg: 73.8
- id: o7
  name: bowl
  color: black
  material: ceramic
  shape: bowl
  size: [0.1704, 0.1704, 0.077]
  at: [0.2484, 0.9057]
  yaw_deg: 57.6
- id: o8
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0604, 0.0604, 0.1313]
  at: [-0.0053, 0.8888]
  yaw_deg: 5.5
