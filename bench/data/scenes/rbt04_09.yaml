surface: ground
objects:
- id: o1
  name: box
  color: brown
  material: plastic
  shape: cuboid
  size: [0.1914, 0.1117, 0.0623]
  at: [0.0145, 0.6787]
  yaw_deg: 55.3
- id: o2
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0557, 0.0557, 0.0231]
  at: [0.2355, 0.5821]
  yaw_deg: 81.6
- id: o3
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1592, 0.0511, 0.0334]
  at: [0.2046, 0.8535]
  yaw_deg: -68.1
- id: o4
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0629, 0.0629, 0.0859]
  at: [-0.1652, 0.7006]
  yaw_deg: 51.4
