surface: ground
objects:
- id: o1
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0522, 0.0522, 0.1127]
  at: [0.0508, 0.655]
  yaw_deg: -32.8
- id: o2
  name: bag
  color: red
  material: plastic
  shape: bag
  size: [0.1101, 0.0514, 0.0659]
  at: [-0.0973, 0.8661]
  yaw_deg: 82.8
- id: o3
  name: bag
  color: pink
  material: plastic
  shape: bag
  size: [0.1096, 0.0589, 0.0859]
  at: [-0.1427, 0.5579]
  yaw_deg: -69.6
- id: o4
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0593, 0.0593, 0.0657]
  at: [0.1209, 0.5562]
  yaw_deg: 29.0
- id: o5
  name: cup
  color: blue
  material: paper
  shape: cylinder
  size: [0.0591, 0.0591, 0.0919]
  at: [0.2769, 0.7263]
  yaw_deg: -29.3
- id: o6
  name: bowl
  color: white
  material: plastic
  shape: bowl
  size: [0.1386, 0.1386, 0.0556]
  at: [0.1902, 0.8624]
  yaw_deg: -39.2
