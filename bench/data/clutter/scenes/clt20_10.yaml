surface: ground
objects:
- id: o1
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.0392, 0.0472, 0.0325]
  at: [-0.2876, 0.6975]
  yaw_deg: 54.2
- id: o2
  name: block
  color: orange
  material: wood
  shape: cuboid
  size: [0.0392, 0.0345, 0.039]
  'on': o1
  yaw_deg: 54.2
- id: o3
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0498, 0.0612, 0.0507]
  at: [0.1965, 0.6425]
  yaw_deg: 72.7
- id: o4
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0498, 0.0398, 0.069]
  'on': o3
  yaw_deg: 72.7
- id: o5
  name: bowl
  color: blue
  material: metal
  shape: bowl
  size: [0.1294, 0.1294, 0.0547]
  at: [-0.1956, 0.912]
  yaw_deg: 78.6
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0565, 0.0565, 0.0548]
  'on': o5
  yaw_deg: 78.6
- id: o7
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1749, 0.1553, 0.0829]
  at: [-0.0737, 0.7336]
  yaw_deg: 83.8
- id: o8
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0411, 0.0553, 0.044]
  'on': o7
  yaw_deg: 83.8
- id: o9
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0631, 0.0631, 0.0609]
  'on': o7
  yaw_deg: 83.8
- id: o10
  name: bottle
  color: green
  material: glass
  shape: cylinder
  size: [0.0556, 0.0556, 0.1413]
  at: [-0.1812, 0.5823]
  yaw_deg: -58.2
- id: o11
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0695, 0.0695, 0.0245]
  at: [-0.2857, 0.8173]
  yaw_deg: -60.4
- id: o12
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0596, 0.0596, 0.0585]
  at: [0.0775, 0.5656]
  yaw_deg: -55.5
- id: o13
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0477, 0.0477, 0.0842]
  at: [-0.2981, 0.891]
  yaw_deg: -31.2
- id: o14
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0563, 0.0563, 0.0954]
  at: [-0.0315, 0.8678]
  yaw_deg: 55.5
- id: o15
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0622, 0.0622, 0.0224]
  at: [0.0544, 0.862]
  yaw_deg: 79.8
- id: o16
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0563, 0.0563, 0.0508]
  at: [0.1166, 0.6855]
  yaw_deg: 21.5
- id: o17
  name: cup
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.0508, 0.0508, 0.0662]
  at: [-0.2884, 0.6095]
  yaw_deg: 1.9
- id: o18
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0608, 0.0608, 0.0989]
  at: [0.1581, 0.7934]
  yaw_deg: 32.1
- id: o19
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.058, 0.058, 0.0816]
  at: [-0.0271, 0.5135]
  yaw_deg: 35.3
- id: o20
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0628, 0.0628, 0.0768]
  at: [-0.1945, 0.7728]
  yaw_deg: 47.7
