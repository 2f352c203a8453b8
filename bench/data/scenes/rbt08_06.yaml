surface: ground
objects:
- id: o1
  name: mug
  color: gray
  material: plastic
  shape: cylinder
  size: [0.0769, 0.0611, 0.083]
  at: [-0.2967, 0.5283]
  yaw_deg: -55.1
- id: o2
  name: block
  color: brown
  material: plastic
  shape: rectangle
  size: [0.0519, 0.0524, 0.0184]
  at: [-0.2117, 0.6368]
  yaw_deg: 38.1
- id: o3
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.1929, 0.1595, 0.0821]
  at: [0.0187, 0.5623]
  yaw_deg: 45.1
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0614, 0.0614, 0.0599]
  at: [0.2375, 0.8063]
  yaw_deg: -80.4
- id: o5
  name: cup
  color: pink
  material: plastic
  shape: cylinder
  size: [0.0641, 0.0641, 0.0617]
  at: [0.1151, 0.8987]
  yaw_deg: 17.7
- id: o6
  name: block
  color: green
  material: wood
  shape: cuboid
  size: [0.058, 0.0537, 0.0709]
  at: [-0.1039, 0.7058]
  yaw_deg: -17.5
- id: o7
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0524, 0.0524, 0.0165]
  at: [0.1681, 0.7091]
  yaw_deg: 43.5
- id: o8
  name: bowl
  color: blue
  material: ceramic
  shape: bowl
  size: [0.1432, 0.1432, 0.073]
  at: [-0.1618, 0.9038]
  yaw_deg: 78.8
