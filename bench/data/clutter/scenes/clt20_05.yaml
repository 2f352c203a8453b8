surface: ground
objects:
- id: o1
  name: block
  color: green
  material: plastic
  shape: cuboid
  size: [0.0319, 0.0378, 0.0531]
  at: [0.2768, 0.5006]
  yaw_deg: -41.3
- id: o2
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0319, 0.0378, 0.0578]
  'on': o1
  yaw_deg: -41.3
- id: o3
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1728, 0.161, 0.0911]
  at: [-0.0908, 0.5688]
  yaw_deg: -38.3
- id: o4
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.06, 0.06, 0.0589]
  'on': o3
  yaw_deg: -38.3
- id: o5
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0477, 0.044, 0.0482]
  'on': o3
  yaw_deg: -38.3
- id: o6
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1672, 0.1355, 0.0844]
  at: [0.2784, 0.9006]
  yaw_deg: 30.3
- id: o7
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0593, 0.0408, 0.0745]
  'on': o6
  yaw_deg: 30.3
- id: o8
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1855, 0.0478, 0.0351]
  at: [-0.2097, 0.8356]
  yaw_deg: 68.0
- id: o9
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1596, 0.0569, 0.0341]
  at: [-0.0291, 0.8824]
  yaw_deg: 19.5
- id: o10
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.066, 0.066, 0.0564]
  at: [0.077, 0.7408]
  yaw_deg: 11.0
- id: o11
  name: block
  color: green
  material: foam
  shape: cuboid
  size: [0.0389, 0.0577, 0.0487]
  at: [0.1003, 0.5026]
  yaw_deg: 67.7
- id: o12
  name: cup
  color: white
  material: glass
  shape: cylinder
  size: [0.0623, 0.0623, 0.0743]
  at: [-0.2693, 0.8665]
  yaw_deg: 17.5
- id: o13
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.182, 0.0489, 0.0335]
  at: [-0.1848, 0.6963]
  yaw_deg: 43.4
- id: o14
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0586, 0.0586, 0.0725]
  at: [0.2343, 0.5501]
  yaw_deg: 87.5
- id: o15
  name: block
  color: orange
  material: wood
  shape: arch
  size: [0.0769, 0.0499, 0.0367]
  at: [0.2692, 0.6848]
  yaw_deg: 43.2
- id: o16
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0529, 0.0529, 0.0614]
  at: [-0.0627, 0.7976]
  yaw_deg: -28.4
- id: o17
  name: mug
  color: red
  material: plastic
  shape: cylinder
  size: [0.0751, 0.0522, 0.0837]
  at: [0.089, 0.6307]
  yaw_deg: -59.0
- id: o18
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0554, 0.0554, 0.099]
  at: [0.1088, 0.8869]
  yaw_deg: 16.8
- id: o19
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0633, 0.0633, 0.0686]
  at: [0.2126, 0.7449]
  yaw_deg: 23.2
- id: o20
  name: cup
  color: pink
  material: ceramic
  shape: cylinder
  size: [0.0554, 0.0554, 0.0752]
  at: [-0.255, 0.5156]
  yaw_deg: 62.3
