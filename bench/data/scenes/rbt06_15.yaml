surface: ground
objects:
- id: o1
  name: bowl
  color: black
  material: wood
  shape: bowl
  size: [0.1787, 0.1787, 0.0479]
  at: [-0.2261, 0.8851]
  yaw_deg: 6.8
- id: o2
  name: cup
  color: pink
  material: ceramic
  shape: cylinder
  size: [0.0594, 0.0594, 0.0868]
  at: [0.1248, 0.5561]
  yaw_deg: -53.2
- id: o3
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1344, 0.053, 0.0305]
  at: [0.1331, 0.7517]
  yaw_deg: -78.8
- id: o4
  name: box
  color: brown
  material: paper
  shape: rectangle
  size: [0.1325, 0.1027, 0.0209]
  at: [0.2752, 0.5136]
  yaw_deg: 70.5
- id: o5
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1897, 0.0573, 0.0344]
  at: [-0.2247, 0.5348]
  yaw_deg: 47.2
- id: o6
  name: bag
  color: white
  material: paper
  shape: bag
  size: [0.108, 0.0588, 0.0972]
  at: [-0.0853, 0.7196]
  yaw_deg: 81.0
