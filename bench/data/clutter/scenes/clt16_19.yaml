surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0643, 0.044, 0.0785]
  at: [0.1829, 0.8603]
  yaw_deg: 22.3
- id: o2
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0412, 0.044, 0.0678]
  'on': o1
  yaw_deg: 22.3
- id: o3
  name: block
  color: pink
  material: plastic
  shape: cuboid
  size: [0.0412, 0.0428, 0.0375]
  'on': o2
  yaw_deg: 22.3
- id: o4
  name: box
  color: white
  material: plastic
  shape: cuboid
  size: [0.1554, 0.1408, 0.0825]
  at: [0.0064, 0.7692]
  yaw_deg: 23.6
- id: o5
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.063, 0.063, 0.053]
  'on': o4
  yaw_deg: 23.6
- id: o6
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0638, 0.0638, 0.0568]
  'on': o4
  yaw_deg: 23.6
- id: o7
  name: box
  color: brown
  material: wood
  shape: cuboid
  size: [0.1496, 0.1172, 0.0937]
  at: [0.2516, 0.596]
  yaw_deg: 61.2
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0577, 0.0577, 0.0561]
  'on': o7
  yaw_deg: 61.2
- id: o9
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0618, 0.0359, 0.0395]
  'on': o7
  yaw_deg: 61.2
- id: o10
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.06, 0.06, 0.097]
  at: [0.0374, 0.5554]
  yaw_deg: -53.5
- id: o11
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1792, 0.049, 0.032]
  at: [-0.2123, 0.6676]
  yaw_deg: 85.0
- id: o12
  name: block
  color: dark green
  material: plastic
  shape: triangular
  size: [0.0488, 0.0503, 0.0566]
  at: [0.2547, 0.7565]
  yaw_deg: -62.5
- id: o13
  name: bag
  color: pink
  material: plastic
  shape: bag
  size: [0.0857, 0.0587, 0.0645]
  at: [-0.0997, 0.6141]
  yaw_deg: -61.1
- id: o14
  name: bag
  color: pink
  material: paper
  shape: rectangle
  size: [0.081, 0.0577, 0.0224]
  at: [-0.2717, 0.8218]
  yaw_deg: 25.8
- id: o15
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0575, 0.0575, 0.0192]
  at: [-0.0842, 0.9046]
  yaw_deg: -25.6
- id: o16
  name: bag
  color: white
  material: fabric
  shape: bag
  size: [0.1068, 0.0584, 0.0695]
  at: [-0.0655, 0.5178]
  yaw_deg: 38.2
