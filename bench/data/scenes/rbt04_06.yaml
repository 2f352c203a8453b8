surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: plastic
  shape: cuboid
  size: [0.0413, 0.0638, 0.0563]
  at: [-0.0645, 0.9124]
  yaw_deg: -24.9
- id: o2
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0506, 0.0506, 0.0218]
  at: [0.0498, 0.6538]
  yaw_deg: 21.8
- id: o3
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0583, 0.0583, 0.0254]
  at: [-0.1093, 0.7303]
  yaw_deg: 85.5
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0542, 0.0542, 0.0576]
  at: [0.208, 0.5821]
  yaw_deg: -52.6
