surface: ground
objects:
- id: o1
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.0527, 0.0527, 0.0518]
  at: [0.2927, 0.5174]
  yaw_deg: 5.2
- id: o2
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0645, 0.0645, 0.0951]
  at: [-0.2895, 0.681]
  yaw_deg: -47.6
- id: o3
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0567, 0.0567, 0.0543]
  at: [0.2009, 0.8923]
  yaw_deg: 46.0
- id: o4
  name: bowl
  color: red
  material: ceramic
  shape: bowl
  size: [0.1741, 0.1741, 0.0793]
  at: [0.2331, 0.7061]
  yaw_deg: 3.4
- id: o5
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0571, 0.0571, 0.0574]
  at: [-0.1394, 0.6813]
  yaw_deg: 16.9
- id: o6
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0575, 0.0575, 0.0987]
  at: [-0.0041, 0.8586]
  yaw_deg: 72.6
