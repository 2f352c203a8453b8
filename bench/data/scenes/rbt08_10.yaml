surface: ground
objects:
- id: o1
  name: bucket
  color: gray
  material: plastic
  shape: cylinder
  size: [0.1759, 0.1759, 0.1438]
  at: [-0.1457, 0.6435]
  yaw_deg: 57.8
- id: o2
  name: jar
  color: brown
  material: plastic
  shape: cylinder
  size: [0.0559, 0.0559, 0.0625]
  at: [-0.1506, 0.8614]
  yaw_deg: -50.6
- id: o3
  name: bowl
  color: pink
  material: ceramic
  shape: bowl
  size: [0.137, 0.137, 0.0603]
  at: [0.0336, 0.9059]
  yaw_deg: -41.5
- id: o4
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1753, 0.0437, 0.0309]
  at: [0.2271, 0.7792]
  yaw_deg: -1.6
- id: o5
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0549, 0.035, 0.0574]
  at: [0.2338, 0.9005]
  yaw_deg: 20.0
- id: o6
  name: cup
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0528, 0.0528, 0.0889]
  at: [0.1428, 0.508]
  yaw_deg: 28.1
- id: o7
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0563, 0.0563, 0.0632]
  at: [0.234, 0.6109]
  yaw_deg: 80.0
- id: o8
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0462, 0.0462, 0.1029]
  at: [-0.2848, 0.7877]
  yaw_deg: -50.2
