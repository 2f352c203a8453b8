surface: ground
objects:
- id: o1
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0554, 0.0554, 0.0866]
  at: [-0.044, 0.8421]
  yaw_deg: -14.3
- id: o2
  name: cup
  color: yellow
  material: glass
  shape: cylinder
  size: [0.0629, 0.0629, 0.0664]
  at: [-0.2298, 0.7654]
  yaw_deg: 61.0
- id: o3
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0564, 0.0564, 0.0624]
  at: [0.2763, 0.8695]
  yaw_deg: 67.3
- id: o4
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0518, 0.0518, 0.0631]
  at: [-0.1504, 0.91]
  yaw_deg: -5.9
- id: o5
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0557, 0.0557, 0.0585]
  at: [0.1827, 0.5015]
  yaw_deg: 11.9
- id: o6
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0361, 0.0323, 0.0281]
  at: [0.2637, 0.5757]
  yaw_deg: -49.8
- id: o7
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0662, 0.0662, 0.0227]
  at: [0.104, 0.6163]
  yaw_deg: -75.0
- id: o8
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0501, 0.0501, 0.0883]
  at: [-0.121, 0.6576]
  yaw_deg: 80.2
