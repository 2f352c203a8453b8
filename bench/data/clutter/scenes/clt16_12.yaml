surface: ground
objects:
- id: o1
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.045, 0.0443, 0.0611]
  at: [-0.0507, 0.5826]
  yaw_deg: -79.4
- id: o2
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0334, 0.039, 0.0543]
  'on': o1
  yaw_deg: -79.4
- id: o3
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0334, 0.039, 0.0615]
  'on': o2
  yaw_deg: -79.4
- id: o4
  name: box
  color: red
  material: plastic
  shape: rectangle
  size: [0.1576, 0.1688, 0.0235]
  at: [0.2552, 0.5459]
  yaw_deg: -80.4
- id: o5
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0555, 0.0361, 0.0342]
  'on': o4
  yaw_deg: -80.4
- id: o6
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0531, 0.0531, 0.0578]
  'on': o4
  yaw_deg: -80.4
- id: o7
  name: tape
  color: black
  material: plastic
  shape: circular
  size: [0.0507, 0.0507, 0.0162]
  at: [-0.2648, 0.7271]
  yaw_deg: 76.3
- id: o8
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1738, 0.0571, 0.0289]
  at: [-0.2319, 0.8243]
  yaw_deg: -39.2
- id: o9
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0486, 0.0486, 0.1191]
  at: [-0.2467, 0.6111]
  yaw_deg: -64.6
- id: o10
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0517, 0.0517, 0.03]
  at: [0.2628, 0.7622]
  yaw_deg: -59.5
- id: o11
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.156, 0.057, 0.0351]
  at: [0.023, 0.7427]
  yaw_deg: -78.3
- id: o12
  name: bottle
  color: light blue
  material: glass
  shape: cylinder
  size: [0.0552, 0.0552, 0.1369]
  at: [0.2477, 0.867]
  yaw_deg: -36.3
- id: o13
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0536, 0.0536, 0.0682]
  at: [-0.1677, 0.6546]
  yaw_deg: -20.3
- id: o14
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0528, 0.0528, 0.0895]
  at: [0.1402, 0.6576]
  yaw_deg: -23.2
- id: o15
  name: bag
  color: black
  material: paper
  shape: bag
  size: [0.1023, 0.0605, 0.0943]
  at: [-0.1411, 0.5263]
  yaw_deg: -17.9
- id: o16
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0624, 0.0624, 0.0255]
  at: [0.1787, 0.7922]
  yaw_deg: 17.5
