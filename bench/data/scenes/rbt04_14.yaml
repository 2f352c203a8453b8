surface: ground
objects:
- id: o1
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0552, 0.0552, 0.0169]
  at: [0.1486, 0.7511]
  yaw_deg: -53.3
- id: o2
  name: bowl
  color: white
  material: wood
  shape: bowl
  size: [0.1733, 0.1733, 0.0499]
  at: [-0.1488, 0.813]
  yaw_deg: -17.1
- id: o3
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0647, 0.0647, 0.0971]
  at: [0.2101, 0.8632]
  yaw_deg: 28.4
- id: o4
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0693, 0.0693, 0.0153]
  at: [-0.192, 0.5512]
  yaw_deg: 60.7
