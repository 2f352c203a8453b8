surface: ground
objects:
- id: o1
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0425, 0.0494, 0.0254]
  at: [-0.0592, 0.5084]
  yaw_deg: 71.6
- id: o2
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0425, 0.0405, 0.0626]
  'on': o1
  yaw_deg: 71.6
- id: o3
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0425, 0.0392, 0.073]
  'on': o2
  yaw_deg: 71.6
- id: o4
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.2109, 0.1233, 0.0952]
  at: [0.1146, 0.906]
  yaw_deg: -82.2
- id: o5
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0591, 0.0591, 0.0621]
  'on': o4
  yaw_deg: -82.2
- id: o6
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0649, 0.0649, 0.0528]
  at: [-0.1901, 0.6225]
  yaw_deg: 34.8
- id: o7
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0605, 0.0605, 0.0271]
  at: [-0.1764, 0.6995]
  yaw_deg: 68.6
- id: o8
  name: mug
  color: blue
  material: metal
  shape: cylinder
  size: [0.0716, 0.0567, 0.0684]
  at: [-0.1878, 0.8853]
  yaw_deg: -65.2
- id: o9
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0514, 0.0514, 0.0666]
  at: [-0.2949, 0.5082]
  yaw_deg: -18.1
- id: o10
  name: bag
  color: white
  material: fabric
  shape: bag
  size: [0.0828, 0.0611, 0.0616]
  at: [0.2884, 0.8249]
  yaw_deg: -74.3
- id: o11
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0597, 0.0597, 0.0835]
  at: [0.0825, 0.5078]
  yaw_deg: -22.8
- id: o12
  name: bag
  color: white
  material: paper
  shape: rectangle
  size: [0.1334, 0.0472, 0.0169]
  at: [-0.1482, 0.8119]
  yaw_deg: 29.7
