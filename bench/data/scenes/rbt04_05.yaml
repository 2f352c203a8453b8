surface: ground
objects:
- id: o1
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0463, 0.0463, 0.115]
  at: [-0.2921, 0.6299]
  yaw_deg: 36.3
- id: o2
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0535, 0.0535, 0.0569]
  at: [0.267, 0.5516]
  yaw_deg: -19.8
- id: o3
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0573, 0.0573, 0.0997]
  at: [-0.0363, 0.8909]
  yaw_deg: -4.7
- id: o4
  name: mug
  color: red
  material: plastic
  shape: cylinder
  size: [0.0806, 0.0572, 0.067]
  at: [-0.1669, 0.5532]
  yaw_deg: 11.5
