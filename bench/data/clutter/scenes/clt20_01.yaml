surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.048, 0.0575, 0.0734]
  at: [0.1297, 0.5224]
  yaw_deg: -8.2
- id: o2
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0441, 0.0575, 0.0781]
  'on': o1
  yaw_deg: -8.2
- id: o3
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0405, 0.0575, 0.0705]
  'on': o2
  yaw_deg: -8.2
- id: o4
  name: bowl
  color: white
  material: ceramic
  shape: bowl
  size: [0.1567, 0.1567, 0.0731]
  at: [-0.0032, 0.6153]
  yaw_deg: 29.0
- id: o5
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0598, 0.0598, 0.0587]
  'on': o4
  yaw_deg: 29.0
- id: o6
  name: box
  color: brown
  material: paper
  shape: cuboid
  size: [0.1905, 0.1703, 0.0897]
  at: [-0.1533, 0.759]
  yaw_deg: -21.6
- id: o7
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0632, 0.0632, 0.0205]
  'on': o6
  yaw_deg: -21.6
- id: o8
  name: block
  color: purple
  material: plastic
  shape: cuboid
  size: [0.0405, 0.0484, 0.0395]
  'on': o6
  yaw_deg: -21.6
- id: o9
  name: tape
  color: black
  material: paper
  shape: circular
  size: [0.0603, 0.0603, 0.0292]
  at: [0.1809, 0.5825]
  yaw_deg: -10.0
- id: o10
  name: block
  color: light blue
  material: foam
  shape: cuboid
  size: [0.0393, 0.0338, 0.075]
  at: [0.1506, 0.8315]
  yaw_deg: -81.4
- id: o11
  name: cup
  color: white
  material: paper
  shape: cylinder
  size: [0.0533, 0.0533, 0.0823]
  at: [0.1381, 0.6598]
  yaw_deg: 40.4
- id: o12
  name: can
  color: yellow
  material: metal
  shape: cylinder
  size: [0.0468, 0.0468, 0.1056]
  at: [-0.0121, 0.8466]
  yaw_deg: 14.3
- id: o13
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1459, 0.0526, 0.0294]
  at: [0.0477, 0.7612]
  yaw_deg: -19.9
- id: o14
  name: tape
  color: white
  material: plastic
  shape: circular
  size: [0.0655, 0.0655, 0.0234]
  at: [0.1315, 0.9097]
  yaw_deg: -18.0
- id: o15
  name: mug
  color: white
  material: ceramic
  shape: cylinder
  size: [0.0748, 0.0594, 0.0838]
  at: [-0.0657, 0.8903]
  yaw_deg: 60.6
- id: o16
  name: can
  color: blue
  material: metal
  shape: cylinder
  size: [0.0467, 0.0467, 0.0872]
  at: [-0.2617, 0.6182]
  yaw_deg: -31.5
- id: o17
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0638, 0.0638, 0.0505]
  at: [0.2587, 0.6246]
  yaw_deg: -72.6
- id: o18
  name: cup
  color: yellow
  material: plastic
  shape: cylinder
  size: [0.0594, 0.0594, 0.0846]
  at: [-0.2973, 0.5514]
  yaw_deg: 16.3
- id: o19
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0593, 0.0593, 0.0585]
  at: [-0.1762, 0.5733]
  yaw_deg: -73.9
- id: o20
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1819, 0.047, 0.0309]
  at: [0.2264, 0.7996]
  yaw_deg: 23.2
