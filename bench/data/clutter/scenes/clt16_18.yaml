surface: ground
objects:
- id: o1
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.0318, 0.0435, 0.0579]
  at: [0.0798, 0.6804]
  yaw_deg: 65.9
- id: o2
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.0318, 0.0303, 0.0482]
  'on': o1
  yaw_deg: 65.9
- id: o3
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0318, 0.0303, 0.0497]
  'on': o2
  yaw_deg: 65.9
- id: o4
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0505, 0.034, 0.0272]
  at: [0.026, 0.54]
  yaw_deg: 85.7
- id: o5
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0505, 0.034, 0.0384]
  'on': o4
  yaw_deg: 85.7
- id: o6
  name: box
  color: brown
  material: plastic
  shape: cuboid
  size: [0.1612, 0.1793, 0.0906]
  at: [-0.2017, 0.7021]
  yaw_deg: -43.3
- id: o7
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0652, 0.0652, 0.055]
  'on': o6
  yaw_deg: -43.3
- id: o8
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.2115, 0.1596, 0.0599]
  at: [-0.0808, 0.89]
  yaw_deg: 39.2
- id: o9
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0567, 0.0567, 0.0508]
  'on': o8
  yaw_deg: 39.2
- id: o10
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0632, 0.0632, 0.058]
  'on': o8
  yaw_deg: 39.2
- id: o11
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0514, 0.0514, 0.0784]
  at: [-0.299, 0.8221]
  yaw_deg: -65.9
- id: o12
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1471, 0.0542, 0.0286]
  at: [-0.1261, 0.5275]
  yaw_deg: -82.9
- id: o13
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0587, 0.0587, 0.0546]
  at: [0.229, 0.6755]
  yaw_deg: 49.1
- id: o14
  name: cup
  color: pink
  material: paper
  shape: cylinder
  size: [0.0514, 0.0514, 0.0886]
  at: [0.2229, 0.5852]
  yaw_deg: -79.4
- id: o15
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0552, 0.0552, 0.1805]
  at: [0.2589, 0.7782]
  yaw_deg: 22.3
- id: o16
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0533, 0.0533, 0.0579]
  at: [0.1274, 0.7986]
  yaw_deg: 0.7
