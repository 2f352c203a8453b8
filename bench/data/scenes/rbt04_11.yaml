surface: ground
objects:
- id: o1
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.059, 0.059, 0.0752]
  at: [0.2793, 0.6284]
  yaw_deg: -34.5
- id: o2
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0617, 0.0617, 0.1]
  at: [-0.011, 0.6021]
  yaw_deg: -52.4
- id: o3
  name: bag
  color: brown
  material: fabric
  shape: bag
  size: [0.0909, 0.0492, 0.107]
  at: [-0.2174, 0.6267]
  yaw_deg: 28.3
- id: o4
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0505, 0.0505, 0.0896]
  at: [-0.0356, 0.7869]
  yaw_deg: 89.7
