surface: ground
objects:
- id: o1
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0633, 0.0633, 0.0598]
  at: [0.2936, 0.691]
  yaw_deg: -23.2
- id: o2
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0709, 0.0591, 0.0856]
  at: [-0.248, 0.7048]
  yaw_deg: -50.6
- id: o3
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0617, 0.0617, 0.0592]
  at: [0.2338, 0.5427]
  yaw_deg: -71.1
- id: o4
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0535, 0.0535, 0.087]
  at: [-0.0437, 0.648]
  yaw_deg: -50.2
- id: o5
  name: cup
  color: blue
  material: glass
  shape: cylinder
  size: [0.0563, 0.0563, 0.0925]
  at: [0.1406, 0.7602]
  yaw_deg: 89.2
- id: o6
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0617, 0.0617, 0.0634]
  at: [0.0715, 0.904]
  yaw_deg: 40.0
