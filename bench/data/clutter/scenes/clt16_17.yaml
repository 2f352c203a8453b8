surface: ground
objects:
- id: o1
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0307, 0.0436, 0.0618]
  at: [0.0314, 0.5959]
  yaw_deg: -15.0
- id: o2
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0307, 0.0331, 0.0657]
  'on': o1
  yaw_deg: -15.0
- id: o3
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0307, 0.0331, 0.0532]
  'on': o2
  yaw_deg: -15.0
- id: o4
  name: box
  color: white
  material: wood
  shape: cuboid
  size: [0.1886, 0.1702, 0.0676]
  at: [0.1609, 0.8843]
  yaw_deg: 70.7
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0556, 0.0556, 0.0559]
  'on': o4
  yaw_deg: 70.7
- id: o6
  name: mug
  color: white
  material: plastic
  shape: cylinder
  size: [0.0682, 0.0536, 0.0753]
  at: [-0.281, 0.7462]
  yaw_deg: -63.2
- id: o7
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0503, 0.0503, 0.0243]
  at: [0.0577, 0.75]
  yaw_deg: 50.5
- id: o8
  name: bag
  color: white
  material: plastic
  shape: bag
  size: [0.1326, 0.0453, 0.0678]
  at: [-0.1997, 0.8508]
  yaw_deg: -68.9
- id: o9
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0576, 0.0576, 0.0607]
  at: [0.0031, 0.8096]
  yaw_deg: -27.7
- id: o10
  name: bottle
  color: light blue
  material: plastic
  shape: cylinder
  size: [0.0521, 0.0521, 0.1539]
  at: [-0.1447, 0.5953]
  yaw_deg: -4.1
- id: o11
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0572, 0.0572, 0.1512]
  at: [0.1957, 0.5204]
  yaw_deg: 81.7
- id: o12
  name: bag
  color: blue
  material: paper
  shape: bag
  size: [0.1021, 0.0467, 0.0848]
  at: [0.1033, 0.6489]
  yaw_deg: -65.0
- id: o13
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0559, 0.0559, 0.0727]
  at: [-0.2883, 0.6428]
  yaw_deg: 12.5
- id: o14
  name: mug
  color: black
  material: ceramic
  shape: cylinder
  size: [0.0687, 0.0613, 0.0826]
  at: [-0.0201, 0.5132]
  yaw_deg: -13.2
- id: o15
  name: bag
  color: blue
  material: plastic
  shape: rectangle
  size: [0.1216, 0.0513, 0.0101]
  at: [-0.1088, 0.8237]
  yaw_deg: -82.8
- id: o16
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1684, 0.0529, 0.0344]
  at: [-0.0379, 0.6343]
  yaw_deg: 56.3
