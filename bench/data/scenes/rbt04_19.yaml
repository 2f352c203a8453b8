surface: ground
objects:
- id: o1
  name: cup
  color: pink
  material: plastic
  shape: cylinder
  size: [0.0612, 0.0612, 0.0876]
  at: [0.2642, 0.7229]
  yaw_deg: -45.7
- id: o2
  name: box
  color: blue
  material: wood
  shape: cuboid
  size: [0.1916, 0.1481, 0.0764]
  at: [-0.2248, 0.8694]
  yaw_deg: 89.7
- id: o3
  name: jar
  color: white
  material: glass
  shape: cylinder
  size: [0.0657, 0.0657, 0.0929]
  at: [-0.1894, 0.5602]
  yaw_deg: -67.8
- id: o4
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0664, 0.0664, 0.028]
  at: [-0.0171, 0.5668]
  yaw_deg: 6.0
