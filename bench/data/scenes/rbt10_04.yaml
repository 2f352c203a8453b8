surface: ground
objects:
- id: o1
  name: mug
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0766, 0.0501, 0.0783]
  at: [-0.1251, 0.574]
  yaw_deg: 67.0
- id: o2
  name: mug
  color: gray
  material: ceramic
  shape: cylinder
  size: [0.0841, 0.0528, 0.0736]
  at: [-0.0304, 0.8514]
  yaw_deg: -39.5
- id: o3
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0428, 0.0428, 0.1672]
  at: [-0.0658, 0.7148]
  yaw_deg: 66.0
- id: o4
  name: bottle
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0491, 0.0491, 0.1418]
  at: [-0.2989, 0.6164]
  yaw_deg: 56.5
- id: o5
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0572, 0.0572, 0.0741]
  at: [-0.2257, 0.8588]
  yaw_deg: -60.6
- id: o6
  name: bag
  color: red
  material: fabric
  shape: bag
  size: [0.1225, 0.0502, 0.0938]
  at: [0.1917, 0.5739]
  yaw_deg: 20.5
- id: o7
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.058, 0.058, 0.0563]
  at: [0.2701, 0.7139]
  yaw_deg: -24.1
- id: o8
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0453, 0.0338, 0.0728]
  at: [0.0305, 0.5503]
  yaw_deg: 78.3
- id: o9
  name: bottle
  color: white
  material: plastic
  shape: cylinder
  size: [0.0569, 0.0569, 0.1338]
  at: [0.0881, 0.6929]
  yaw_deg: 56.0
- id: o10
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1606, 0.0406, 0.0339]
  at: [0.2198, 0.9093]
  yaw_deg: 77.8
