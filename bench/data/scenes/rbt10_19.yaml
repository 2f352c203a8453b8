surface: ground
objects:
- id: o1
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0524, 0.0524, 0.0838]
  at: [-0.2591, 0.5308]
  yaw_deg: 52.7
- id: o2
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0357, 0.0464, 0.0448]
  at: [0.0988, 0.797]
  yaw_deg: -30.5
- id: o3
  name: bucket
  color: gray
  material: metal
  shape: cylinder
  size: [0.1306, 0.1306, 0.1379]
  at: [-0.0501, 0.6774]
  yaw_deg: 77.7
- id: o4
  name: cup
  color: yellow
  material: paper
  shape: cylinder
  size: [0.0584, 0.0584, 0.0775]
  at: [-0.0437, 0.5178]
  yaw_deg: 23.1
- id: o5
  name: box
  color: blue
  material: wood
  shape: rectangle
  size: [0.1992, 0.1632, 0.023]
  at: [0.231, 0.6104]
  yaw_deg: -15.1
- id: o6
  name: block
  color: black
  material: plastic
  shape: cuboid
  size: [0.0364, 0.0307, 0.0375]
  at: [0.2864, 0.7722]
  yaw_deg: 15.6
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0655, 0.0655, 0.0543]
  at: [-0.273, 0.6829]
  yaw_deg: 40.5
- id: o8
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1323, 0.0581, 0.0304]
  at: [-0.2489, 0.9165]
  yaw_deg: 61.8
- id: o9
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.063, 0.063, 0.058]
  at: [-0.1259, 0.8347]
  yaw_deg: -40.5
- id: o10
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0525, 0.0525, 0.0232]
  at: [0.2127, 0.8887]
  yaw_deg: 77.5
