surface: ground
objects:
- id: o1
  name: block
  color: yellow
  material: foam
  shape: cuboid
  size: [0.0479, 0.0648, 0.0503]
  at: [-0.2516, 0.6179]
  yaw_deg: -5.2
- id: o2
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0329, 0.0434, 0.0417]
  'on': o1
  yaw_deg: -5.2
- id: o3
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0329, 0.0434, 0.0673]
  'on': o2
  yaw_deg: -5.2
- id: o4
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.053, 0.0348, 0.0316]
  at: [0.0241, 0.8763]
  yaw_deg: 67.2
- id: o5
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.053, 0.0348, 0.0675]
  'on': o4
  yaw_deg: 67.2
- id: o6
  name: box
  color: white
  material: wood
  shape: cuboid
  size: [0.141, 0.1453, 0.0784]
  at: [0.2389, 0.7216]
  yaw_deg: -73.5
- id: o7
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.066, 0.066, 0.0587]
  'on': o6
  yaw_deg: -73.5
- id: o8
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0549, 0.0549, 0.0603]
  at: [-0.1016, 0.5108]
  yaw_deg: -53.3
- id: o9
  name: cup
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0537, 0.0537, 0.0938]
  at: [-0.168, 0.7497]
  yaw_deg: 20.3
- id: o10
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0489, 0.0489, 0.0703]
  at: [-0.0263, 0.9027]
  yaw_deg: -82.5
- id: o11
  name: cup
  color: white
  material: plastic
  shape: cylinder
  size: [0.0537, 0.0537, 0.0629]
  at: [0.0009, 0.811]
  yaw_deg: -22.7
- id: o12
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0647, 0.0647, 0.022]
  at: [0.238, 0.8705]
  yaw_deg: 12.7
- id: o13
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0638, 0.0638, 0.0158]
  at: [0.2727, 0.549]
  yaw_deg: -31.2
- id: o14
  name: block
  color: white
  material: plastic
  shape: cylinder
  size: [0.0357, 0.0357, 0.0354]
  at: [-0.2588, 0.5047]
  yaw_deg: 85.5
- id: o15
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1662, 0.0513, 0.0318]
  at: [-0.1474, 0.6508]
  yaw_deg: 55.5
- id: o16
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.1216, 0.0537, 0.0988]
  at: [0.166, 0.9153]
  yaw_deg: 52.7
- id: o17
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0568, 0.0568, 0.0471]
  at: [0.0636, 0.7626]
  yaw_deg: -35.2
- id: o18
  name: mug
  color: black
  material: ceramic
  shape: cylinder
  size: [0.069, 0.0502, 0.0684]
  at: [0.1189, 0.6662]
  yaw_deg: -0.9
- id: o19
  name: bottle
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0544, 0.0544, 0.1526]
  at: [-0.0266, 0.6616]
  yaw_deg: -74.1
- id: o20
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.0843, 0.0501, 0.0889]
  at: [-0.0818, 0.8651]
  yaw_deg: -42.5
