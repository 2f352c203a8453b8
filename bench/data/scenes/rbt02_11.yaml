surface: ground
objects:
- id: o1
  name: bowl
  color: pink
  material: plastic
  shape: bowl
  size: [0.1377, 0.1377, 0.0676]
  at: [-0.2707, 0.9193]
  yaw_deg: 11.5
- id: o2
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0647, 0.0647, 0.0217]
  at: [-0.1932, 0.5718]
  yaw_deg: 29.4
