surface: ground
objects:
- id: o1
  name: block
  color: black
  material: plastic
  shape: triangular
  size: [0.0546, 0.0549, 0.0392]
  at: [0.2272, 0.6287]
  yaw_deg: 18.5
- id: o2
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.058, 0.058, 0.0687]
  at: [-0.0105, 0.5456]
  yaw_deg: 26.7
- id: o3
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0536, 0.0536, 0.0763]
  at: [0.0956, 0.8049]
  yaw_deg: 63.5
- id: o4
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0686, 0.0686, 0.0241]
  at: [-0.2834, 0.8066]
  yaw_deg: 82.9
