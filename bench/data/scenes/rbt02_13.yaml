surface: ground
objects:
- id: o1
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0575, 0.0575, 0.0524]
  at: [0.2767, 0.7611]
  yaw_deg: 62.7
- id: o2
  name: bag
  color: pink
  material: fabric
  shape: rectangle
  size: [0.0836, 0.058, 0.0114]
  at: [0.0682, 0.8396]
  yaw_deg: 50.5
