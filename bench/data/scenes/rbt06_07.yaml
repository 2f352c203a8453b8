surface: ground
objects:
- id: o1
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.069, 0.069, 0.0192]
  at: [0.232, 0.8547]
  yaw_deg: 51.0
- id: o2
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0522, 0.0522, 0.0245]
  at: [-0.2895, 0.9029]
  yaw_deg: 86.2
- id: o3
  name: cup
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0643, 0.0643, 0.096]
  at: [-0.0449, 0.6705]
  yaw_deg: 40.1
- id: o4
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0468, 0.0468, 0.1244]
  at: [-0.2975, 0.5742]
  yaw_deg: 57.1
- id: o5
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0638, 0.0638, 0.0203]
  at: [-0.1771, 0.7459]
  yaw_deg: -78.8
- id: o6
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.1166, 0.0602, 0.0695]
  at: [0.1244, 0.5569]
  yaw_deg: -45.4
