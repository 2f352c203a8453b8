surface: ground
objects:
- id: o1
  name: box
  color: white
  material: wood
  shape: rectangle
  size: [0.2042, 0.1096, 0.0306]
  at: [0.2075, 0.6042]
  yaw_deg: 14.8
- id: o2
  name: bowl
  color: red
  material: ceramic
  shape: bowl
  size: [0.1313, 0.1313, 0.0526]
  at: [-0.0469, 0.5426]
  yaw_deg: -66.7
- id: o3
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0592, 0.0592, 0.0522]
  at: [-0.0208, 0.7094]
  yaw_deg: 78.2
- id: o4
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0579, 0.0579, 0.0874]
  at: [0.2321, 0.7614]
  yaw_deg: -35.5
- id: o5
  name: block
  color: purple
  material: wood
  shape: circular
  size: [0.0355, 0.0355, 0.0179]
  at: [0.017, 0.9084]
  yaw_deg: -40.5
- id: o6
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0623, 0.0623, 0.0487]
  at: [-0.2734, 0.8277]
  yaw_deg: 63.1
