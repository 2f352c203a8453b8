surface: ground
objects:
- id: o1
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0433, 0.0421, 0.0316]
  at: [-0.1541, 0.8352]
  yaw_deg: -65.7
- id: o2
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0433, 0.0421, 0.0327]
  'on': o1
  yaw_deg: -65.7
- id: o3
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0448, 0.0615, 0.06]
  at: [0.0881, 0.7629]
  yaw_deg: -5.9
- id: o4
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.0448, 0.0615, 0.0666]
  'on': o3
  yaw_deg: -5.9
- id: o5
  name: bowl
  color: blue
  material: wood
  shape: bowl
  size: [0.1645, 0.1645, 0.066]
  at: [0.2216, 0.5704]
  yaw_deg: 39.3
- id: o6
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0631, 0.0631, 0.0618]
  'on': o5
  yaw_deg: 39.3
- id: o7
  name: mug
  color: red
  material: plastic
  shape: cylinder
  size: [0.0804, 0.0599, 0.0695]
  at: [0.2936, 0.8046]
  yaw_deg: 72.3
- id: o8
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.0892, 0.058, 0.0672]
  at: [0.043, 0.8849]
  yaw_deg: 50.5
- id: o9
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0502, 0.0502, 0.0959]
  at: [-0.1649, 0.7662]
  yaw_deg: 37.0
- id: o10
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0393, 0.0405, 0.0539]
  at: [0.167, 0.841]
  yaw_deg: 61.8
- id: o11
  name: tape
  color: black
  material: plastic
  shape: circular
  size: [0.0558, 0.0558, 0.0279]
  at: [0.1028, 0.5318]
  yaw_deg: 55.7
- id: o12
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.056, 0.056, 0.0948]
  at: [0.0089, 0.6413]
  yaw_deg: -78.1
