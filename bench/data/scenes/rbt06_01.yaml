surface: ground
objects:
- id: o1
  name: block
  color: green
  material: wood
  shape: arch
  size: [0.0647, 0.0428, 0.0334]
  at: [0.0213, 0.6727]
  yaw_deg: -36.3
- id: o2
  name: bucket
  color: yellow
  material: metal
  shape: cylinder
  size: [0.1793, 0.1793, 0.119]
  at: [-0.148, 0.587]
  yaw_deg: -81.4
- id: o3
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0568, 0.0568, 0.0633]
  at: [0.0216, 0.8204]
  yaw_deg: -76.3
- id: o4
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1898, 0.043, 0.0319]
  at: [0.2806, 0.8102]
  yaw_deg: 20.3
- id: o5
  name: box
  color: white
  material: wood
  shape: rectangle
  size: [0.2066, 0.1663, 0.0275]
  at: [0.2357, 0.5689]
  yaw_deg: 74.3
- id: o6
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0585, 0.0585, 0.0598]
  at: [-0.2063, 0.8648]
  yaw_deg: -71.9
