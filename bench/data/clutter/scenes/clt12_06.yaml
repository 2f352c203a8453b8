surface: ground
objects:
- id: o1
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0449, 0.057, 0.0541]
  at: [-0.0202, 0.5791]
  yaw_deg: -40.4
- id: o2
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0449, 0.0312, 0.06]
  'on': o1
  yaw_deg: -40.4
- id: o3
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0597, 0.0567, 0.039]
  at: [0.0983, 0.5238]
  yaw_deg: 26.2
- id: o4
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0568, 0.0419, 0.0532]
  'on': o3
  yaw_deg: 26.2
- id: o5
  name: block
  color: brown
  material: wood
  shape: cuboid
  size: [0.0421, 0.0419, 0.0481]
  'on': o4
  yaw_deg: 26.2
- id: o6
  name: box
  color: white
  material: paper
  shape: cuboid
  size: [0.218, 0.1509, 0.0642]
  at: [-0.2432, 0.5731]
  yaw_deg: 37.7
- id: o7
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0617, 0.0617, 0.052]
  'on': o6
  yaw_deg: 37.7
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0569, 0.0569, 0.0562]
  'on': o6
  yaw_deg: 37.7
- id: o9
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0658, 0.0658, 0.0295]
  at: [-0.0906, 0.8299]
  yaw_deg: -66.8
- id: o10
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0556, 0.0556, 0.0202]
  at: [0.0382, 0.708]
  yaw_deg: -7.9
- id: o11
  name: bottle
  color: blue
  material: glass
  shape: cylinder
  size: [0.0476, 0.0476, 0.1264]
  at: [-0.0522, 0.7162]
  yaw_deg: 63.8
- id: o12
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0603, 0.0603, 0.1592]
  at: [-0.2055, 0.8323]
  yaw_deg: -22.5
