surface: ground
objects:
- id: o1
  name: block
  color: yellow
  material: wood
  shape: cuboid
  size: [0.0308, 0.0543, 0.0363]
  at: [-0.1695, 0.6381]
  yaw_deg: 77.8
- id: o2
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0308, 0.048, 0.072]
  'on': o1
  yaw_deg: 77.8
- id: o3
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0308, 0.0372, 0.0403]
  'on': o2
  yaw_deg: 77.8
- id: o4
  name: box
  color: red
  material: paper
  shape: cuboid
  size: [0.204, 0.1729, 0.0577]
  at: [0.1914, 0.6261]
  yaw_deg: -88.1
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0561, 0.0561, 0.0624]
  'on': o4
  yaw_deg: -88.1
- id: o6
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0561, 0.0561, 0.0188]
  'on': o4
  yaw_deg: -88.1
- id: o7
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1561, 0.0408, 0.0345]
  at: [0.0012, 0.8503]
  yaw_deg: -89.3
- id: o8
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0598, 0.0598, 0.0578]
  at: [0.0911, 0.8258]
  yaw_deg: -56.0
- id: o9
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0458, 0.0331, 0.0769]
  at: [0.2079, 0.8977]
  yaw_deg: 61.2
- id: o10
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0578, 0.0578, 0.0909]
  at: [-0.2297, 0.6998]
  yaw_deg: 88.9
- id: o11
  name: cup
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.052, 0.052, 0.0991]
  at: [-0.1593, 0.791]
  yaw_deg: -12.5
- id: o12
  name: bottle
  color: light blue
  material: plastic
  shape: cylinder
  size: [0.0477, 0.0477, 0.1401]
  at: [-0.2063, 0.5197]
  yaw_deg: -51.9
