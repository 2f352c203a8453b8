surface: ground
objects:
- id: o1
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0588, 0.0588, 0.0592]
  at: [0.2635, 0.7002]
  yaw_deg: -85.9
- id: o2
  name: bucket
  color: gray
  material: metal
  shape: cylinder
  size: [0.1596, 0.1596, 0.1376]
  at: [-0.0654, 0.8893]
  yaw_deg: 29.6
- id: o3
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0467, 0.0467, 0.0857]
  at: [0.0381, 0.7375]
  yaw_deg: 63.0
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0637, 0.0637, 0.0523]
  at: [-0.0668, 0.5795]
  yaw_deg: 86.1
- id: o5
  name: mug
  color: gray
  material: plastic
  shape: cylinder
  size: [0.0694, 0.0526, 0.0694]
  at: [0.1754, 0.8696]
  yaw_deg: -35.7
- id: o6
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0502, 0.0502, 0.0891]
  at: [-0.2641, 0.8955]
  yaw_deg: -37.7
- id: o7
  name: cup
  color: pink
  material: plastic
  shape: cylinder
  size: [0.065, 0.065, 0.0711]
  at: [0.1492, 0.6287]
  yaw_deg: 62.1
- id: o8
  name: bucket
  color: silver
  material: metal
  shape: cylinder
  size: [0.1219, 0.1219, 0.1418]
  at: [-0.2038, 0.6612]
  yaw_deg: -0.8
