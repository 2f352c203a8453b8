surface: ground
objects:
- id: o1
  name: bowl
  color: red
  material: wood
  shape: bowl
  size: [0.1284, 0.1284, 0.0729]
  at: [0.0124, 0.6848]
  yaw_deg: -36.6
- id: o2
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0609, 0.0609, 0.0228]
  at: [-0.2312, 0.5412]
  yaw_deg: 68.7
