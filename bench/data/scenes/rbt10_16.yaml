surface: ground
objects:
- id: o1
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.043, 0.043, 0.1506]
  at: [0.1191, 0.6713]
  yaw_deg: -65.0
- id: o2
  name: bag
  color: white
  material: paper
  shape: bag
  size: [0.1059, 0.0553, 0.0945]
  at: [0.0513, 0.8267]
  yaw_deg: 14.3
- id: o3
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0654, 0.0654, 0.0178]
  at: [-0.296, 0.9089]
  yaw_deg: -54.7
- id: o4
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.053, 0.053, 0.0491]
  at: [-0.0946, 0.893]
  yaw_deg: 44.6
- id: o5
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.0835, 0.0584, 0.0705]
  at: [0.0154, 0.5611]
  yaw_deg: 42.8
- id: o6
  name: box
  color: blue
  material: wood
  shape: cuboid
  size: [0.1798, 0.149, 0.0587]
  at: [0.2794, 0.5334]
  yaw_deg: -71.0
- id: o7
  name: tape
  color: black
  material: plastic
  shape: circular
  size: [0.0513, 0.0513, 0.0211]
  at: [-0.2729, 0.7913]
  yaw_deg: 61.2
- id: o8
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0536, 0.0536, 0.1827]
  at: [0.2902, 0.8292]
  yaw_deg: -18.7
- id: o9
  name: bowl
  color: white
  material: metal
  shape: bowl
  size: [0.1368, 0.1368, 0.0693]
  at: [-0.1081, 0.6767]
  yaw_deg: -60.2
- id: o10
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0503, 0.0503, 0.0212]
  at: [-0.2933, 0.6629]
  yaw_deg: 15.1
