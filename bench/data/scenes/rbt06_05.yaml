surface: ground
objects:
- id: o1
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0618, 0.0618, 0.053]
  at: [-0.0623, 0.9116]
  yaw_deg: -2.5
- id: o2
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0652, 0.0652, 0.0509]
  at: [0.1892, 0.535]
  yaw_deg: 84.1
- id: o3
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0612, 0.0612, 0.0787]
  at: [0.2141, 0.8438]
  yaw_deg: 84.3
- id: o4
  name: box
  color: white
  material: plastic
  shape: cuboid
  size: [0.1873, 0.1541, 0.082]
  at: [-0.2387, 0.7476]
  yaw_deg: -3.3
- id: o5
  name: block
  color: purple
  material: plastic
  shape: triangular
  size: [0.0437, 0.0325, 0.0463]
  at: [-0.051, 0.7546]
  yaw_deg: 1.0
- id: o6
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0546, 0.0546, 0.0186]
  at: [0.2858, 0.6299]
  yaw_deg: 69.8
