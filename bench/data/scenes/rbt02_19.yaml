surface: ground
objects:
- id: o1
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.0684, 0.0617, 0.0788]
  at: [0.1727, 0.6597]
  yaw_deg: -76.3
- id: o2
  name: mug
  color: black
  material: metal
  shape: cylinder
  size: [0.0824, 0.057, 0.0833]
  at: [-0.0302, 0.8793]
  yaw_deg: 25.5
