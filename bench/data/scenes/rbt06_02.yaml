surface: ground
objects:
- id: o1
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1817, 0.0529, 0.0286]
  at: [0.0875, 0.7112]
  yaw_deg: -65.8
- id: o2
  name: box
  color: red
  material: plastic
  shape: cuboid
  size: [0.2076, 0.1682, 0.0954]
  at: [-0.1559, 0.754]
  yaw_deg: 25.6
- id: o3
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0582, 0.0582, 0.065]
  at: [0.2935, 0.7671]
  yaw_deg: -55.7
- id: o4
  name: block
  color: white
  material: wood
  shape: cuboid
  size: [0.0635, 0.0318, 0.0627]
  at: [0.1781, 0.5311]
  yaw_deg: -23.8
- id: o5
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0482, 0.0482, 0.0804]
  at: [0.0403, 0.896]
  yaw_deg: -68.4
- id: o6
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0573, 0.0573, 0.1098]
  at: [0.1908, 0.8437]
  yaw_deg: -7.0
