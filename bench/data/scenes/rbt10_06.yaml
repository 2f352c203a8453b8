surface: ground
objects:
- id: o1
  name: bag
  color: white
  material: paper
  shape: bag
  size: [0.1245, 0.0514, 0.0807]
  at: [0.2816, 0.7401]
  yaw_deg: 67.2
- id: o2
  name: bucket
  color: silver
  material: metal
  shape: cylinder
  size: [0.1249, 0.1249, 0.1224]
  at: [-0.1265, 0.8562]
  yaw_deg: -74.9
- id: o3
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0632, 0.0632, 0.0488]
  at: [-0.2997, 0.8292]
  yaw_deg: 69.2
- id: o4
  name: bucket
  color: silver
  material: plastic
  shape: cylinder
  size: [0.1758, 0.1758, 0.0908]
  at: [0.1287, 0.8625]
  yaw_deg: -20.6
- id: o5
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0512, 0.0512, 0.1053]
  at: [0.2512, 0.5167]
  yaw_deg: -87.1
- id: o6
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.068, 0.068, 0.02]
  at: [-0.1566, 0.6886]
  yaw_deg: -29.6
- id: o7
  name: bag
  color: blue
  material: fabric
  shape: bag
  size: [0.1043, 0.0613, 0.0908]
  at: [-0.0009, 0.5772]
  yaw_deg: -76.0
- id: o8
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0506, 0.0506, 0.095]
  at: [-0.1098, 0.5254]
  yaw_deg: 12.4
- id: o9
  name: bag
  color: pink
  material: fabric
  shape: bag
  size: [0.1008, 0.0558, 0.0884]
  at: [-0.2662, 0.5325]
  yaw_deg: -36.6
- id: o10
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0564, 0.0564, 0.0939]
  at: [0.1494, 0.5991]
  yaw_deg: -42.2
