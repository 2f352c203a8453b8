surface: ground
objects:
- id: o1
  name: tape
  color: silver
  material: plastic
  shape: circular
  size: [0.0675, 0.0675, 0.0177]
  at: [-0.287, 0.846]
  yaw_deg: -6.4
- id: o2
  name: tape
  color: silver
  material: paper
  shape: circular
  size: [0.0572, 0.0572, 0.0209]
  at: [-0.2703, 0.5577]
  yaw_deg: 27.6
- id: o3
  name: cup
  color: pink
  material: ceramic
  shape: cylinder
  size: [0.059, 0.059, 0.065]
  at: [0.2641, 0.5623]
  yaw_deg: -69.8
- id: o4
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0608, 0.0608, 0.0629]
  at: [-0.0942, 0.7533]
  yaw_deg: -74.8
- id: o5
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0658, 0.0658, 0.053]
  at: [0.1585, 0.8231]
  yaw_deg: -50.6
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0562, 0.0562, 0.0596]
  at: [0.2539, 0.7397]
  yaw_deg: 15.0
