surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.061, 0.0484, 0.0796]
  at: [0.295, 0.5938]
  yaw_deg: 28.4
- id: o2
  name: block
  color: black
  material: wood
  shape: cuboid
  size: [0.0542, 0.0484, 0.0418]
  'on': o1
  yaw_deg: 28.4
- id: o3
  name: box
  color: brown
  material: plastic
  shape: cuboid
  size: [0.1841, 0.1705, 0.0542]
  at: [-0.0928, 0.8627]
  yaw_deg: -85.8
- id: o4
  name: tape
  color: black
  material: plastic
  shape: circular
  size: [0.0623, 0.0623, 0.02]
  'on': o3
  yaw_deg: -85.8
- id: o5
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.2134, 0.1169, 0.085]
  at: [0.2703, 0.8432]
  yaw_deg: 46.3
- id: o6
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0349, 0.0367, 0.0519]
  'on': o5
  yaw_deg: 46.3
- id: o7
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.059, 0.059, 0.0178]
  'on': o5
  yaw_deg: 46.3
- id: o8
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0548, 0.0548, 0.0802]
  at: [0.1086, 0.5217]
  yaw_deg: -85.2
- id: o9
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.032, 0.059, 0.0577]
  at: [-0.2439, 0.8598]
  yaw_deg: -80.1
- id: o10
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0575, 0.0575, 0.019]
  at: [0.065, 0.9143]
  yaw_deg: -34.0
- id: o11
  name: block
  color: orange
  material: foam
  shape: cuboid
  size: [0.044, 0.0606, 0.0263]
  at: [-0.0105, 0.5141]
  yaw_deg: -51.4
- id: o12
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0614, 0.0614, 0.0566]
  at: [-0.0212, 0.7099]
  yaw_deg: -81.2
