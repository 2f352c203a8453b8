surface: ground
objects:
- id: o1
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0577, 0.0577, 0.046]
  at: [-0.1707, 0.5553]
  yaw_deg: 89.3
- id: o2
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0572, 0.0572, 0.0852]
  at: [0.2675, 0.5897]
  yaw_deg: -71.3
- id: o3
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.1893, 0.1593, 0.0571]
  at: [0.1175, 0.6726]
  yaw_deg: 69.9
- id: o4
  name: bag
  color: pink
  material: fabric
  shape: bag
  size: [0.09, 0.0503, 0.108]
  at: [-0.0919, 0.6982]
  yaw_deg: 51.5
