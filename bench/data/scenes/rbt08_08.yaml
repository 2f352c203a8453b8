surface: ground
objects:
- id: o1
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1324, 0.0583, 0.028]
  at: [-0.2337, 0.7863]
  yaw_deg: 29.5
- id: o2
  name: mug
  color: gray
  material: ceramic
  shape: cylinder
  size: [0.0727, 0.0562, 0.0759]
  at: [0.1362, 0.534]
  yaw_deg: 43.9
- id: o3
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0764, 0.0567, 0.0674]
  at: [-0.0499, 0.8948]
  yaw_deg: 69.8
- id: o4
  name: box
  color: blue
  material: plastic
  shape: cuboid
  size: [0.1414, 0.1377, 0.0736]
  at: [-0.1139, 0.5869]
  yaw_deg: -48.9
- id: o5
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0672, 0.0672, 0.0185]
  at: [0.1979, 0.8199]
  yaw_deg: -49.7
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.064, 0.064, 0.0626]
  at: [0.1472, 0.6732]
  yaw_deg: -25.2
- id: o7
  name: pear
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.0539, 0.0539, 0.0822]
  at: [-0.2918, 0.5357]
  yaw_deg: 44.9
- id: o8
  name: block
  color: white
  material: plastic
  shape: cuboid
  size: [0.0383, 0.0518, 0.0396]
  at: [0.293, 0.9167]
  yaw_deg: -23.1
