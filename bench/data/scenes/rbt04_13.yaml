surface: ground
objects:
- id: o1
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0572, 0.0572, 0.0921]
  at: [-0.2778, 0.6459]
  yaw_deg: -10.1
- id: o2
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0525, 0.0525, 0.0248]
  at: [0.0067, 0.7182]
  yaw_deg: 41.7
- id: o3
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0591, 0.0591, 0.0503]
  at: [-0.1939, 0.804]
  yaw_deg: -61.3
- id: o4
  name: bag
  color: brown
  material: paper
  shape: bag
  size: [0.1157, 0.0482, 0.0643]
  at: [0.2355, 0.5657]
  yaw_deg: 72.1
