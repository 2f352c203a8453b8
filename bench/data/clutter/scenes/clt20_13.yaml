surface: ground
objects:
- id: o1
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0436, 0.0365, 0.0759]
  at: [0.2436, 0.8397]
  yaw_deg: 30.6
- id: o2
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0396, 0.0365, 0.0608]
  'on': o1
  yaw_deg: 30.6
- id: o3
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0464, 0.0419, 0.0653]
  at: [0.0523, 0.548]
  yaw_deg: -52.5
- id: o4
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0464, 0.0419, 0.0763]
  'on': o3
  yaw_deg: -52.5
- id: o5
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0464, 0.0308, 0.0685]
  'on': o4
  yaw_deg: -52.5
- id: o6
  name: bowl
  color: pink
  material: metal
  shape: bowl
  size: [0.1534, 0.1534, 0.0507]
  at: [-0.167, 0.8804]
  yaw_deg: -37.5
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0586, 0.0586, 0.0632]
  'on': o6
  yaw_deg: -37.5
- id: o8
  name: bag
  color: red
  material: paper
  shape: bag
  size: [0.0956, 0.0502, 0.0772]
  at: [0.1679, 0.5353]
  yaw_deg: -23.1
- id: o9
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0581, 0.0581, 0.0786]
  at: [-0.0651, 0.5805]
  yaw_deg: 72.6
- id: o10
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0529, 0.0529, 0.0668]
  at: [0.2591, 0.7686]
  yaw_deg: -28.9
- id: o11
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0583, 0.0583, 0.0615]
  at: [0.2115, 0.6651]
  yaw_deg: -83.3
- id: o12
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0618, 0.0618, 0.0624]
  at: [-0.1968, 0.6568]
  yaw_deg: -3.6
- id: o13
  name: mug
  color: gray
  material: ceramic
  shape: cylinder
  size: [0.0784, 0.0579, 0.0762]
  at: [-0.1218, 0.7017]
  yaw_deg: 84.7
- id: o14
  name: mug
  color: red
  material: metal
  shape: cylinder
  size: [0.0828, 0.0586, 0.0743]
  at: [-0.2925, 0.5315]
  yaw_deg: -52.0
- id: o15
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.156, 0.0587, 0.0286]
  at: [0.0523, 0.7954]
  yaw_deg: 81.7
- id: o16
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0586, 0.0586, 0.0667]
  at: [0.1495, 0.8612]
  yaw_deg: 40.5
- id: o17
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0543, 0.0543, 0.0203]
  at: [-0.1753, 0.5634]
  yaw_deg: -38.7
- id: o18
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0614, 0.0544, 0.0604]
  at: [0.1135, 0.6623]
  yaw_deg: 23.4
- id: o19
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0532, 0.0532, 0.0787]
  at: [0.0125, 0.6776]
  yaw_deg: -37.4
- id: o20
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0501, 0.0501, 0.0944]
  at: [-0.0372, 0.8759]
  yaw_deg: 1.4
