surface: ground
objects:
- id: o1
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0461, 0.0461, 0.1291]
  at: [-0.138, 0.89]
  yaw_deg: -62.2
- id: o2
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0529, 0.0529, 0.0759]
  at: [0.1655, 0.8023]
  yaw_deg: 86.9
- id: o3
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0588, 0.0588, 0.0745]
  at: [-0.2402, 0.5646]
  yaw_deg: 89.3
- id: o4
  name: bag
  color: pink
  material: fabric
  shape: rectangle
  size: [0.0807, 0.0611, 0.0218]
  at: [-0.0611, 0.5018]
  yaw_deg: 15.2
- id: o5
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0575, 0.0575, 0.0921]
  at: [-0.257, 0.9016]
  yaw_deg: 72.4
- id: o6
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0533, 0.0533, 0.0961]
  at: [0.2366, 0.5053]
  yaw_deg: 84.4
- id: o7
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1381, 0.0453, 0.0332]
  at: [0.2818, 0.7595]
  yaw_deg: 65.2
- id: o8
  name: box
  color: blue
  material: plastic
  shape: rectangle
  size: [0.1204, 0.1064, 0.0394]
  at: [-0.1725, 0.699]
  yaw_deg: -40.2
- id: o9
  name: bucket
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.1361, 0.1361, 0.1402]
  at: [0.1219, 0.6273]
  yaw_deg: -85.6
- id: o10
  name: bag
  color: red
  material: plastic
  shape: bag
  size: [0.1102, 0.0578, 0.0942]
  at: [0.0009, 0.7973]
  yaw_deg: -17.1
