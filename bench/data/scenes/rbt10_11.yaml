surface: ground
objects:
- id: o1
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0557, 0.0557, 0.0524]
  at: [-0.0244, 0.6811]
  yaw_deg: -11.6
- id: o2
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1892, 0.1753, 0.0773]
  at: [-0.1166, 0.8427]
  yaw_deg: -64.2
- id: o3
  name: bucket
  color: silver
  material: plastic
  shape: cylinder
  size: [0.1223, 0.1223, 0.0996]
  at: [0.0853, 0.5611]
  yaw_deg: 85.6
- id: o4
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1477, 0.0501, 0.0323]
  at: [-0.2889, 0.5949]
  yaw_deg: -44.0
- id: o5
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0533, 0.0533, 0.1052]
  at: [0.1278, 0.9107]
  yaw_deg: 41.2
- id: o6
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0519, 0.0519, 0.1123]
  at: [-0.2752, 0.7432]
  yaw_deg: -65.6
- id: o7
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0593, 0.0593, 0.0953]
  at: [0.2386, 0.6936]
  yaw_deg: -16.1
- id: o8
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0552, 0.0552, 0.0567]
  at: [0.0938, 0.7615]
  yaw_deg: 5.5
- id: o9
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1523, 0.0519, 0.0346]
  at: [0.2579, 0.8211]
  yaw_deg: 7.2
- id: o10
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0552, 0.0552, 0.0282]
  at: [0.2808, 0.5143]
  yaw_deg: 85.8
