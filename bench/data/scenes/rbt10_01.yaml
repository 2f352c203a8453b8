surface: ground
objects:
- id: o1
  name: cup
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0558, 0.0558, 0.0819]
  at: [-0.274, 0.6197]
  yaw_deg: 61.3
- id: o2
  name: box
  color: red
  material: plastic
  shape: cuboid
  size: [0.1362, 0.1181, 0.0769]
  at: [0.1939, 0.9059]
  yaw_deg: -41.0
- id: o3
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.057, 0.057, 0.0749]
  at: [-0.2585, 0.8015]
  yaw_deg: 6.6
- id: o4
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0614, 0.0614, 0.1534]
  at: [-0.1118, 0.7376]
  yaw_deg: 27.8
- id: o5
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0561, 0.0561, 0.0893]
  at: [-0.0081, 0.9076]
  yaw_deg: 17.5
- id: o6
  name: bag
  color: brown
  material: plastic
  shape: bag
  size: [0.1362, 0.0509, 0.0744]
  at: [0.2471, 0.733]
  yaw_deg: 31.4
- id: o7
  name: bowl
  color: white
  material: ceramic
  shape: bowl
  size: [0.1745, 0.1745, 0.0669]
  at: [0.0442, 0.6376]
  yaw_deg: 84.6
- id: o8
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.061, 0.061, 0.0159]
  at: [0.2425, 0.5319]
  yaw_deg: 33.6
- id: o9
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0549, 0.0549, 0.0987]
  at: [-0.2133, 0.919]
  yaw_deg: -19.1
- id: o10
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0641, 0.0641, 0.0875]
  at: [-0.172, 0.5138]
  yaw_deg: -74.5
