surface: ground
objects:
- id: o1
  name: cup
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0582, 0.0582, 0.0667]
  at: [0.0538, 0.9184]
  yaw_deg: -53.6
- id: o2
  name: cup
  color: white
  material: ceramic
  shape: cylinder
  size: [0.057, 0.057, 0.0643]
  at: [0.2768, 0.6962]
  yaw_deg: 19.6
- id: o3
  name: bowl
  color: green
  material: plastic
  shape: bowl
  size: [0.1453, 0.1453, 0.0474]
  at: [-0.1368, 0.5286]
  yaw_deg: 39.5
- id: o4
  name: bottle
  color: white
  material: glass
  shape: cylinder
  size: [0.0479, 0.0479, 0.1505]
  at: [-0.2727, 0.9136]
  yaw_deg: 19.2
