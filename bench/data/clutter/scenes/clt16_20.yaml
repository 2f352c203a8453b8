surface: ground
objects:
- id: o1
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0602, 0.0598, 0.033]
  at: [0.2494, 0.553]
  yaw_deg: -47.3
- id: o2
  name: block
  color: light blue
  material: plastic
  shape: cuboid
  size: [0.0405, 0.0554, 0.072]
  'on': o1
  yaw_deg: -47.3
- id: o3
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0328, 0.0488, 0.0406]
  'on': o2
  yaw_deg: -47.3
- id: o4
  name: box
  color: red
  material: plastic
  shape: rectangle
  size: [0.1724, 0.1176, 0.0358]
  at: [-0.1986, 0.8256]
  yaw_deg: 36.3
- id: o5
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0382, 0.0437, 0.0758]
  'on': o4
  yaw_deg: 36.3
- id: o6
  name: bag
  color: white
  material: plastic
  shape: bag
  size: [0.0869, 0.0526, 0.0965]
  at: [0.0469, 0.6339]
  yaw_deg: 26.0
- id: o7
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0585, 0.0585, 0.0833]
  at: [0.0116, 0.5018]
  yaw_deg: -75.6
- id: o8
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0647, 0.0488, 0.0657]
  at: [0.2618, 0.775]
  yaw_deg: -68.7
- id: o9
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0636, 0.0636, 0.0206]
  at: [-0.0937, 0.5347]
  yaw_deg: -0.2
- id: o10
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1527, 0.0594, 0.0347]
  at: [0.2074, 0.8952]
  yaw_deg: 62.4
- id: o11
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0631, 0.0631, 0.0864]
  at: [0.1184, 0.5038]
  yaw_deg: 61.6
- id: o12
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0626, 0.0608, 0.0747]
  at: [-0.2465, 0.5114]
  yaw_deg: 53.4
- id: o13
  name: mug
  color: white
  material: plastic
  shape: cylinder
  size: [0.0757, 0.0578, 0.0862]
  at: [-0.0462, 0.7573]
  yaw_deg: 6.3
- id: o14
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1628, 0.0599, 0.0305]
  at: [0.0811, 0.914]
  yaw_deg: 26.9
- id: o15
  name: bottle
  color: light blue
  material: glass
  shape: cylinder
  size: [0.0617, 0.0617, 0.1285]
  at: [-0.2282, 0.6591]
  yaw_deg: -37.8
- id: o16
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0622, 0.0622, 0.0628]
  at: [0.1117, 0.7555]
  yaw_deg: 51.0
