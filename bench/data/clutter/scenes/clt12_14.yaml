surface: ground
objects:
- id: o1
  name: block
  color: blue
  material: foam
  shape: cuboid
  size: [0.0449, 0.0313, 0.0347]
  at: [-0.2639, 0.8745]
  yaw_deg: -43.4
- id: o2
  name: block
  color: dark green
  material: foam
  shape: cuboid
  size: [0.0449, 0.0313, 0.0288]
  'on': o1
  yaw_deg: -43.4
- id: o3
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0425, 0.0313, 0.0452]
  'on': o2
  yaw_deg: -43.4
- id: o4
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.04, 0.0384, 0.0352]
  at: [-0.056, 0.8325]
  yaw_deg: -66.9
- id: o5
  name: block
  color: brown
  material: plastic
  shape: cuboid
  size: [0.04, 0.0384, 0.0494]
  'on': o4
  yaw_deg: -66.9
- id: o6
  name: box
  color: white
  material: plastic
  shape: rectangle
  size: [0.2024, 0.1113, 0.0222]
  at: [-0.0356, 0.6079]
  yaw_deg: 69.1
- id: o7
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0587, 0.0587, 0.0579]
  'on': o6
  yaw_deg: 69.1
- id: o8
  name: block
  color: green
  material: foam
  shape: rectangle
  size: [0.0624, 0.0439, 0.0127]
  'on': o6
  yaw_deg: 69.1
- id: o9
  name: box
  color: blue
  material: wood
  shape: cuboid
  size: [0.1652, 0.1584, 0.086]
  at: [-0.1749, 0.7059]
  yaw_deg: 53.3
- id: o10
  name: block
  color: dark green
  material: wood
  shape: cuboid
  size: [0.0371, 0.0397, 0.0548]
  'on': o9
  yaw_deg: 53.3
- id: o11
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0569, 0.0569, 0.0511]
  'on': o9
  yaw_deg: 53.3
- id: o12
  name: mug
  color: white
  material: metal
  shape: cylinder
  size: [0.0847, 0.0582, 0.0659]
  at: [0.1375, 0.728]
  yaw_deg: -36.6
