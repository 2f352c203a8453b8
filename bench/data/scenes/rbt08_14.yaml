surface: ground
objects:
- id: o1
  name: bucket
  color: green
  material: plastic
  shape: cylinder
  size: [0.1568, 0.1568, 0.1139]
  at: [-0.2121, 0.8826]
  yaw_deg: 3.3
- id: o2
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0557, 0.0557, 0.0173]
  at: [0.0439, 0.8446]
  yaw_deg: 52.2
- id: o3
  name: bag
  color: brown
  material: fabric
  shape: bag
  size: [0.1126, 0.0602, 0.0953]
  at: [0.2285, 0.9133]
  yaw_deg: -81.8
- id: o4
  name: bag
  color: white
  material: plastic
  shape: rectangle
  size: [0.0822, 0.0479, 0.0206]
  at: [-0.1961, 0.5774]
  yaw_deg: -53.7
- id: o5
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0561, 0.0561, 0.1649]
  at: [-0.2386, 0.714]
  yaw_deg: 3.7
- id: o6
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1799, 0.1234, 0.0735]
  at: [0.2258, 0.5312]
  yaw_deg: 53.0
- id: o7
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0598, 0.0598, 0.0621]
  at: [0.0894, 0.7096]
  yaw_deg: -64.6
- id: o8
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1844, 0.0546, 0.0292]
  at: [-0.0329, 0.6708]
  yaw_deg: 83.9
