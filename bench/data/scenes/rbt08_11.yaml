surface: ground
objects:
- id: o1
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1369, 0.0432, 0.0283]
  at: [-0.219, 0.9106]
  yaw_deg: -6.7
- id: o2
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0556, 0.0556, 0.0489]
  at: [0.101, 0.7721]
  yaw_deg: 33.2
- id: o3
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0524, 0.0524, 0.0972]
  at: [-0.0363, 0.8587]
  yaw_deg: 56.4
- id: o4
  name: bowl
  color: black
  material: ceramic
  shape: bowl
  size: [0.1221, 0.1221, 0.06]
  at: [0.2485, 0.8702]
  yaw_deg: -86.1
- id: o5
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0556, 0.0556, 0.0283]
  at: [-0.1605, 0.6933]
  yaw_deg: -56.1
- id: o6
  name: mug
  color: red
  material: ceramic
  shape: cylinder
  size: [0.077, 0.0571, 0.0743]
  at: [-0.0926, 0.5614]
  yaw_deg: 43.1
- id: o7
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0487, 0.0487, 0.1146]
  at: [-0.0186, 0.6757]
  yaw_deg: 73.0
- id: o8
  name: bowl
  color: green
  material: plastic
  shape: bowl
  size: [0.1484, 0.1484, 0.0759]
  at: [0.2301, 0.6328]
  yaw_deg: 56.2
