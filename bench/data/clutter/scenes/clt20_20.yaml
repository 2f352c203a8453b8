surface: ground
objects:
- id: o1
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0452, 0.0583, 0.0327]
  at: [-0.144, 0.6628]
  yaw_deg: -18.6
- id: o2
  name: block
  color: blue
  material: plastic
  shape: cuboid
  size: [0.0305, 0.0404, 0.041]
  'on': o1
  yaw_deg: -18.6
- id: o3
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.0305, 0.0379, 0.0508]
  'on': o2
  yaw_deg: -18.6
- id: o4
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0305, 0.0498, 0.0395]
  at: [0.1141, 0.5086]
  yaw_deg: -52.2
- id: o5
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0305, 0.0498, 0.0707]
  'on': o4
  yaw_deg: -52.2
- id: o6
  name: box
  color: blue
  material: plastic
  shape: cuboid
  size: [0.1413, 0.129, 0.0918]
  at: [-0.1882, 0.9031]
  yaw_deg: 57.7
- id: o7
  name: tape
  color: blue
  material: plastic
  shape: circular
  size: [0.0631, 0.0631, 0.0258]
  'on': o6
  yaw_deg: 57.7
- id: o8
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0656, 0.0656, 0.018]
  at: [-0.1615, 0.5429]
  yaw_deg: 30.9
- id: o9
  name: mug
  color: blue
  material: metal
  shape: cylinder
  size: [0.075, 0.0553, 0.0883]
  at: [-0.0879, 0.5956]
  yaw_deg: 64.5
- id: o10
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0579, 0.0579, 0.1435]
  at: [0.1883, 0.5106]
  yaw_deg: 79.7
- id: o11
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.06, 0.06, 0.0572]
  at: [0.045, 0.7149]
  yaw_deg: -43.4
- id: o12
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0576, 0.0576, 0.0985]
  at: [0.1554, 0.6668]
  yaw_deg: 19.9
- id: o13
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0599, 0.0599, 0.0526]
  at: [-0.2702, 0.7093]
  yaw_deg: -22.0
- id: o14
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0576, 0.0576, 0.0914]
  at: [0.0088, 0.8081]
  yaw_deg: -28.1
- id: o15
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0539, 0.0539, 0.1175]
  at: [0.1292, 0.8788]
  yaw_deg: -56.6
- id: o16
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0538, 0.0538, 0.0823]
  at: [-0.0913, 0.7615]
  yaw_deg: 2.1
- id: o17
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0584, 0.0584, 0.172]
  at: [0.0124, 0.6312]
  yaw_deg: -47.3
- id: o18
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0521, 0.0521, 0.0512]
  at: [0.1461, 0.789]
  yaw_deg: 72.9
- id: o19
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0578, 0.0578, 0.073]
  at: [0.2823, 0.804]
  yaw_deg: -3.3
- id: o20
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0489, 0.0489, 0.0971]
  at: [0.0134, 0.5432]
  yaw_deg: 28.0
