surface: ground
objects:
- id: o1
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0301, 0.0338, 0.0637]
  at: [-0.0832, 0.7194]
  yaw_deg: 71.6
- id: o2
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0301, 0.0338, 0.0706]
  'on': o1
  yaw_deg: 71.6
- id: o3
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0491, 0.0484, 0.0538]
  at: [0.0298, 0.5553]
  yaw_deg: 89.3
- id: o4
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0491, 0.0427, 0.0491]
  'on': o3
  yaw_deg: 89.3
- id: o5
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0491, 0.0366, 0.072]
  'on': o4
  yaw_deg: 89.3
- id: o6
  name: box
  color: red
  material: wood
  shape: rectangle
  size: [0.2103, 0.1445, 0.0374]
  at: [-0.2057, 0.5591]
  yaw_deg: 5.2
- id: o7
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0606, 0.0606, 0.054]
  'on': o6
  yaw_deg: 5.2
- id: o8
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0574, 0.0574, 0.0244]
  'on': o6
  yaw_deg: 5.2
- id: o9
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0478, 0.0478, 0.0804]
  at: [-0.1432, 0.8393]
  yaw_deg: -58.6
- id: o10
  name: mug
  color: gray
  material: plastic
  shape: cylinder
  size: [0.0765, 0.0508, 0.0826]
  at: [0.2338, 0.8002]
  yaw_deg: -63.6
- id: o11
  name: mug
  color: black
  material: metal
  shape: cylinder
  size: [0.0849, 0.0501, 0.067]
  at: [0.1114, 0.6258]
  yaw_deg: 84.9
- id: o12
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0412, 0.0412, 0.1541]
  at: [0.2749, 0.578]
  yaw_deg: 64.7
- id: o13
  name: mug
  color: black
  material: metal
  shape: cylinder
  size: [0.0833, 0.0523, 0.0816]
  at: [0.2463, 0.6806]
  yaw_deg: 86.9
- id: o14
  name: mug
  color: gray
  material: metal
  shape: cylinder
  size: [0.0786, 0.0523, 0.0723]
  at: [-0.0699, 0.8961]
  yaw_deg: 4.0
- id: o15
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0529, 0.0529, 0.0882]
  at: [0.0523, 0.6813]
  yaw_deg: 39.2
- id: o16
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1706, 0.0532, 0.0355]
  at: [-0.25, 0.7918]
  yaw_deg: -30.7
