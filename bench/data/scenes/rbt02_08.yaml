surface: ground
objects:
- id: o1
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0559, 0.0559, 0.0577]
  at: [-0.172, 0.8563]
  yaw_deg: -47.0
- id: o2
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0503, 0.0503, 0.0862]
  at: [-0.1542, 0.7332]
  yaw_deg: -43.2
