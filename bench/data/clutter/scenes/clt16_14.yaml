surface: ground
objects:
- id: o1
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0547, 0.0619, 0.0605]
  at: [0.2333, 0.9168]
  yaw_deg: 11.3
- id: o2
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.0315, 0.0531, 0.0739]
  'on': o1
  yaw_deg: 11.3
- id: o3
  name: bowl
  color: black
  material: wood
  shape: bowl
  size: [0.1775, 0.1775, 0.0526]
  at: [0.0726, 0.645]
  yaw_deg: -80.8
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0575, 0.0575, 0.054]
  'on': o3
  yaw_deg: -80.8
- id: o5
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0533, 0.0533, 0.0531]
  'on': o3
  yaw_deg: -80.8
- id: o6
  name: bag
  color: white
  material: plastic
  shape: bag
  size: [0.1156, 0.0497, 0.0747]
  at: [0.0825, 0.857]
  yaw_deg: 15.7
- id: o7
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0654, 0.0654, 0.0267]
  at: [-0.2298, 0.793]
  yaw_deg: -24.2
- id: o8
  name: bag
  color: red
  material: paper
  shape: bag
  size: [0.0997, 0.05, 0.1045]
  at: [-0.2913, 0.8295]
  yaw_deg: 72.6
- id: o9
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0535, 0.0535, 0.0978]
  at: [-0.1863, 0.5768]
  yaw_deg: 22.5
- id: o10
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0572, 0.0572, 0.0662]
  at: [-0.1189, 0.8416]
  yaw_deg: 14.8
- id: o11
  name: bottle
  color: white
  material: glass
  shape: cylinder
  size: [0.06, 0.06, 0.1244]
  at: [-0.1176, 0.5194]
  yaw_deg: 5.5
- id: o12
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0545, 0.0545, 0.1416]
  at: [-0.0355, 0.7572]
  yaw_deg: 79.8
- id: o13
  name: bottle
  color: white
  material: glass
  shape: cylinder
  size: [0.0414, 0.0414, 0.189]
  at: [-0.1906, 0.7306]
  yaw_deg: -84.8
- id: o14
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0572, 0.0571, 0.0508]
  at: [-0.1854, 0.8755]
  yaw_deg: -31.3
- id: o15
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0501, 0.0501, 0.0996]
  at: [-0.083, 0.6998]
  yaw_deg: -72.8
- id: o16
  name: mug
  color: red
  material: metal
  shape: cylinder
  size: [0.0784, 0.0549, 0.0775]
  at: [-0.2883, 0.5636]
  yaw_deg: 57.1
