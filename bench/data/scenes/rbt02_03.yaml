surface: ground
objects:
- id: o1
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0553, 0.0553, 0.0945]
  at: [0.1206, 0.5807]
  yaw_deg: -30.0
- id: o2
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0826, 0.0562, 0.0738]
  at: [0.0474, 0.6904]
  yaw_deg: -56.7
