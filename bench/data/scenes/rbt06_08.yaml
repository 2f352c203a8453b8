surface: ground
objects:
- id: o1
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0517, 0.0517, 0.0285]
  at: [0.2084, 0.9076]
  yaw_deg: 71.4
- id: o2
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0442, 0.0442, 0.1673]
  at: [-0.18, 0.5052]
  yaw_deg: 83.3
- id: o3
  name: bucket
  color: green
  material: metal
  shape: cylinder
  size: [0.1552, 0.1552, 0.1498]
  at: [-0.0628, 0.6566]
  yaw_deg: 81.3
- id: o4
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.142, 0.0591, 0.0355]
  at: [-0.1056, 0.8649]
  yaw_deg: 45.2
- id: o5
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0556, 0.0556, 0.0885]
  at: [0.2818, 0.6519]
  yaw_deg: -52.5
- id: o6
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0563, 0.0563, 0.072]
  at: [0.0892, 0.5803]
  yaw_deg: 81.2
