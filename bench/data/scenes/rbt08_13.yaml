surface: ground
objects:
- id: o1
  name: bucket
  color: orange
  material: metal
  shape: cylinder
  size: [0.1357, 0.1357, 0.1001]
  at: [-0.0931, 0.5395]
  yaw_deg: -66.7
- id: o2
  name: block
  color: brown
  material: foam
  shape: cuboid
  size: [0.0414, 0.0445, 0.0315]
  at: [0.2863, 0.5221]
  yaw_deg: -20.0
- id: o3
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0551, 0.0551, 0.0636]
  at: [0.0798, 0.5393]
  yaw_deg: 52.0
- id: o4
  name: bucket
  color: blue
  material: metal
  shape: cylinder
  size: [0.153, 0.153, 0.1462]
  at: [-0.2001, 0.7509]
  yaw_deg: 48.8
- id: o5
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0638, 0.0638, 0.0762]
  at: [-0.2823, 0.5715]
  yaw_deg: 88.5
- id: o6
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.0701, 0.0526, 0.0657]
  at: [0.0382, 0.8997]
  yaw_deg: 77.4
- id: o7
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1603, 0.0507, 0.0354]
  at: [0.2138, 0.8635]
  yaw_deg: -70.5
- id: o8
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0597, 0.0597, 0.0238]
  at: [0.2489, 0.6645]
  yaw_deg: -19.7
