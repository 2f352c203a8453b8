surface: ground
objects:
- id: o1
  name: box
  color: blue
  material: wood
  shape: cuboid
  size: [0.2187, 0.1039, 0.0859]
  at: [0.0665, 0.6384]
  yaw_deg: 81.5
- id: o2
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0579, 0.0579, 0.0988]
  at: [0.2568, 0.7222]
  yaw_deg: 10.7
- id: o3
  name: block
  color: white
  material: foam
  shape: cuboid
  size: [0.0471, 0.0451, 0.0507]
  at: [0.2968, 0.513]
  yaw_deg: -63.5
- id: o4
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0591, 0.0591, 0.0469]
  at: [-0.0773, 0.6516]
  yaw_deg: 7.6
- id: o5
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0622, 0.0622, 0.0792]
  at: [0.1539, 0.8472]
  yaw_deg: 52.0
- id: o6
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1642, 0.0538, 0.0348]
  at: [-0.2607, 0.6236]
  yaw_deg: -9.1
- id: o7
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0493, 0.0432, 0.0693]
  at: [-0.0214, 0.8969]
  yaw_deg: -58.7
- id: o8
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0594, 0.0502, 0.0256]
  at: [-0.2625, 0.7518]
  yaw_deg: 24.9
- id: o9
  name: bag
  color: white
  material: plastic
  shape: rectangle
  size: [0.0807, 0.0509, 0.016]
  at: [0.296, 0.91]
  yaw_deg: -54.9
- id: o10
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.0933, 0.0609, 0.0806]
  at: [-0.1737, 0.8485]
  yaw_deg: -51.5
