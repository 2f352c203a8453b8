surface: ground
objects:
- id: o1
  name: mug
  color: blue
  material: plastic
  shape: cylinder
  size: [0.0777, 0.0565, 0.0851]
  at: [0.1795, 0.5017]
  yaw_deg: -42.7
- id: o2
  name: banana
  color: green
  material: natural
  shape: ellipsoid
  size: [0.1335, 0.0546, 0.0327]
  at: [0.0312, 0.661]
  yaw_deg: 56.7
- id: o3
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0565, 0.0565, 0.0546]
  at: [0.2464, 0.7888]
  yaw_deg: -22.4
- id: o4
  name: box
  color: white
  material: wood
  shape: cuboid
  size: [0.2052, 0.1533, 0.0732]
  at: [-0.1999, 0.8097]
  yaw_deg: -37.9
- id: o5
  name: bag
  color: white
  material: paper
  shape: rectangle
  size: [0.0919, 0.06, 0.0265]
  at: [-0.2905, 0.5286]
  yaw_deg: -68.4
- id: o6
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0546, 0.0546, 0.0584]
  at: [0.2943, 0.5794]
  yaw_deg: -13.5
- id: o7
  name: bag
  color: pink
  material: paper
  shape: bag
  size: [0.0894, 0.0573, 0.1039]
  at: [0.0445, 0.8845]
  yaw_deg: -59.0
- id: o8
  name: bucket
  color: silver
  material: plastic
  shape: cylinder
  size: [0.1353, 0.1353, 0.0981]
  at: [-0.1084, 0.507]
  yaw_deg: -75.2
