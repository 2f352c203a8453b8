surface: ground
objects:
- id: o1
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.1747, 0.1146, 0.0921]
  at: [-0.0611, 0.5682]
  yaw_deg: 52.3
- id: o2
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0543, 0.0543, 0.0795]
  at: [-0.1054, 0.8727]
  yaw_deg: -56.9
- id: o3
  name: apple
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0536, 0.0536, 0.0592]
  at: [0.1184, 0.5235]
  yaw_deg: 64.9
- id: o4
  name: bucket
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.1537, 0.1537, 0.1046]
  at: [0.1307, 0.7088]
  yaw_deg: -29.9
- id: o5
  name: block
  color: orange
  material: plastic
  shape: cuboid
  size: [0.0526, 0.0625, 0.0385]
  at: [-0.2534, 0.7695]
  yaw_deg: -69.6
- id: o6
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1733, 0.053, 0.0329]
  at: [0.2051, 0.9038]
  yaw_deg: -48.7
