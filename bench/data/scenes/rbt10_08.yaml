surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0333, 0.055, 0.0591]
  at: [0.0972, 0.8805]
  yaw_deg: 82.3
- id: o2
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0632, 0.0632, 0.0804]
  at: [-0.2417, 0.8654]
  yaw_deg: 22.2
- id: o3
  name: mug
  color: red
  material: metal
  shape: cylinder
  size: [0.0779, 0.06, 0.079]
  at: [0.0704, 0.7571]
  yaw_deg: 64.4
- id: o4
  name: box
  color: white
  material: plastic
  shape: rectangle
  size: [0.1366, 0.1035, 0.0349]
  at: [-0.0333, 0.5895]
  yaw_deg: -34.2
- id: o5
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0547, 0.0547, 0.0239]
  at: [0.2316, 0.7268]
  yaw_deg: -70.8
- id: o6
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0492, 0.0492, 0.1152]
  at: [0.1825, 0.5552]
  yaw_deg: -51.9
- id: o7
  name: cup
  color: white
  material: paper
  shape: cylinder
  size: [0.0599, 0.0599, 0.0802]
  at: [-0.1208, 0.7494]
  yaw_deg: 71.3
- id: o8
  name: bottle
  color: white
  material: glass
  shape: cylinder
  size: [0.0455, 0.0455, 0.1397]
  at: [0.2921, 0.92]
  yaw_deg: 1.9
- id: o9
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0514, 0.0514, 0.0813]
  at: [-0.0981, 0.9159]
  yaw_deg: -18.4
- id: o10
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0686, 0.0686, 0.022]
  at: [-0.2896, 0.6238]
  yaw_deg: 76.4
