surface: ground
objects:
- id: o1
  name: bowl
  color: pink
  material: plastic
  shape: bowl
  size: [0.1778, 0.1778, 0.0708]
  at: [-0.2219, 0.5753]
  yaw_deg: -74.3
- id: o2
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0554, 0.0554, 0.0576]
  at: [0.0442, 0.8822]
  yaw_deg: 70.1
- id: o3
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.061, 0.061, 0.0596]
  at: [-0.0315, 0.5533]
  yaw_deg: 53.9
- id: o4
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0604, 0.0604, 0.0677]
  at: [0.2965, 0.8777]
  yaw_deg: 66.2
- id: o5
  name: bag
  color: white
  material: fabric
  shape: bag
  size: [0.0949, 0.0549, 0.0827]
  at: [-0.0515, 0.7612]
  yaw_deg: 33.6
- id: o6
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1489, 0.0461, 0.0353]
  at: [0.1932, 0.7695]
  yaw_deg: -64.4
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.064, 0.064, 0.052]
  at: [-0.2492, 0.8304]
  yaw_deg: -72.5
- id: o8
  name: block
  color: red
  material: wood
  shape: rectangle
  size: [0.0493, 0.0378, 0.0089]
  at: [-0.1112, 0.9173]
  yaw_deg: 21.0
- id: o9
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.058, 0.058, 0.0885]
  at: [0.0372, 0.6609]
  yaw_deg: 31.6
- id: o10
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1503, 0.0569, 0.0349]
  at: [0.2084, 0.5943]
  yaw_deg: -5.6
