surface: ground
objects:
- id: o1
  name: box
  color: brown
  material: wood
  shape: cuboid
  size: [0.1309, 0.1164, 0.0503]
  at: [0.1314, 0.7036]
  yaw_deg: -89.8
- id: o2
  name: mug
  color: blue
  material: metal
  shape: cylinder
  size: [0.0751, 0.0611, 0.0734]
  at: [0.1152, 0.503]
  yaw_deg: 71.1
- id: o3
  name: block
  color: brown
  material: plastic
  shape: cuboid
  size: [0.0638, 0.0478, 0.0769]
  at: [-0.1555, 0.8306]
  yaw_deg: -78.8
- id: o4
  name: block
  color: black
  material: wood
  shape: arch
  size: [0.0683, 0.0613, 0.0435]
  at: [-0.0554, 0.644]
  yaw_deg: -26.1
- id: o5
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0577, 0.0577, 0.1754]
  at: [0.2912, 0.6654]
  yaw_deg: -75.3
- id: o6
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0464, 0.0346, 0.0795]
  at: [-0.2475, 0.6173]
  yaw_deg: -50.3
- id: o7
  name: block
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0568, 0.0568, 0.0298]
  at: [-0.04, 0.8449]
  yaw_deg: 6.1
- id: o8
  name: block
  color: brown
  material: plastic
  shape: cuboid
  size: [0.0427, 0.0575, 0.0487]
  at: [0.2454, 0.877]
  yaw_deg: -37.9
