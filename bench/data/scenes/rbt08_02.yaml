surface: ground
objects:
- id: o1
  name: cup
  color: pink
  material: glass
  shape: cylinder
  size: [0.0537, 0.0537, 0.066]
  at: [-0.2427, 0.5429]
  yaw_deg: -6.0
- id: o2
  name: cup
  color: white
  material: paper
  shape: cylinder
  size: [0.0512, 0.0512, 0.0758]
  at: [0.2491, 0.7453]
  yaw_deg: -32.0
- id: o3
  name: bowl
  color: green
  material: metal
  shape: bowl
  size: [0.1347, 0.1347, 0.0453]
  at: [0.0358, 0.8043]
  yaw_deg: -31.5
- id: o4
  name: pear
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0551, 0.0551, 0.0978]
  at: [-0.1679, 0.6928]
  yaw_deg: 60.1
- id: o5
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0683, 0.0683, 0.0196]
  at: [-0.0424, 0.57]
  yaw_deg: 42.4
- id: o6
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0566, 0.0566, 0.0635]
  at: [0.1583, 0.6595]
  yaw_deg: -54.8
- id: o7
  name: tape
  color: white
  material: paper
  shape: circular
  size: [0.0519, 0.0519, 0.0169]
  at: [0.2036, 0.8497]
  yaw_deg: -29.5
- id: o8
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0536, 0.0536, 0.0636]
  at: [-0.245, 0.8489]
  yaw_deg: 84.0
