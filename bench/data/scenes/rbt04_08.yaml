surface: ground
objects:
- id: o1
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0637, 0.0637, 0.0246]
  at: [0.2336, 0.5049]
  yaw_deg: 46.5
- id: o2
  name: bowl
  color: pink
  material: wood
  shape: bowl
  size: [0.1508, 0.1508, 0.0575]
  at: [0.1012, 0.7128]
  yaw_deg: -75.7
- id: o3
  name: bowl
  color: pink
  material: ceramic
  shape: bowl
  size: [0.1578, 0.1578, 0.0534]
  at: [-0.1206, 0.7542]
  yaw_deg: -29.1
- id: o4
  name: block
  color: black
  material: wood
  shape: triangular
  size: [0.06, 0.0628, 0.0494]
  at: [-0.1693, 0.5545]
  yaw_deg: -18.8
