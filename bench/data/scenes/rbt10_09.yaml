surface: ground
objects:
- id: o1
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0567, 0.0567, 0.0187]
  at: [-0.1613, 0.9161]
  yaw_deg: -52.6
- id: o2
  name: bag
  color: pink
  material: fabric
  shape: bag
  size: [0.1046, 0.0507, 0.0973]
  at: [-0.2823, 0.84]
  yaw_deg: 22.7
- id: o3
  name: bag
  color: brown
  material: plastic
  shape: rectangle
  size: [0.1393, 0.0512, 0.0299]
  at: [-0.2273, 0.7184]
  yaw_deg: 28.4
- id: o4
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0519, 0.0519, 0.076]
  at: [0.2993, 0.5126]
  yaw_deg: -22.3
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0644, 0.0644, 0.0604]
  at: [-0.0239, 0.5934]
  yaw_deg: 19.6
- id: o6
  name: bag
  color: black
  material: plastic
  shape: bag
  size: [0.139, 0.0504, 0.1011]
  at: [-0.2024, 0.53]
  yaw_deg: 1.7
- id: o7
  name: box
  color: blue
  material: plastic
  shape: cuboid
  size: [0.1354, 0.1356, 0.0823]
  at: [-0.0162, 0.8303]
  yaw_deg: 39.5
- id: o8
  name: mug
  color: gray
  material: plastic
  shape: cylinder
  size: [0.0823, 0.0513, 0.0833]
  at: [0.2019, 0.8882]
  yaw_deg: -59.2
- id: o9
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1406, 0.0453, 0.0293]
  at: [0.281, 0.7369]
  yaw_deg: -9.1
- id: o10
  name: bowl
  color: pink
  material: ceramic
  shape: bowl
  size: [0.1373, 0.1373, 0.0784]
  at: [0.1372, 0.5377]
  yaw_deg: -81.4
