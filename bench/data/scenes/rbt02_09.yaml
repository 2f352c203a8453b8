surface: ground
objects:
- id: o1
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0609, 0.0609, 0.1292]
  at: [0.176, 0.5721]
  yaw_deg: -5.5
- id: o2
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0617, 0.0617, 0.0848]
  at: [-0.0258, 0.6011]
  yaw_deg: 67.0
