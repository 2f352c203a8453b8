surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0374, 0.0646, 0.0604]
  at: [-0.1672, 0.7469]
  yaw_deg: 7.4
- id: o2
  name: bag
  color: pink
  material: paper
  shape: rectangle
  size: [0.1334, 0.0456, 0.0181]
  at: [0.2321, 0.74]
  yaw_deg: -40.6
- id: o3
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0536, 0.0536, 0.0583]
  at: [-0.1375, 0.5561]
  yaw_deg: -27.3
- id: o4
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0594, 0.0327, 0.0318]
  at: [-0.071, 0.8141]
  yaw_deg: -82.0
