surface: ground
objects:
- id: o1
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0451, 0.0564, 0.0338]
  at: [-0.0732, 0.8415]
  yaw_deg: -72.0
- id: o2
  name: block
  color: yellow
  material: plastic
  shape: cuboid
  size: [0.0375, 0.0564, 0.0326]
  'on': o1
  yaw_deg: -72.0
- id: o3
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0375, 0.0516, 0.0645]
  'on': o2
  yaw_deg: -72.0
- id: o4
  name: bowl
  color: red
  material: ceramic
  shape: bowl
  size: [0.1238, 0.1238, 0.074]
  at: [0.0458, 0.8392]
  yaw_deg: -6.1
- id: o5
  name: block
  color: blue
  material: wood
  shape: cuboid
  size: [0.0416, 0.0346, 0.0482]
  'on': o4
  yaw_deg: -6.1
- id: o6
  name: cup
  color: blue
  material: ceramic
  shape: cylinder
  size: [0.0634, 0.0634, 0.0925]
  at: [0.2233, 0.6402]
  yaw_deg: -52.3
- id: o7
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0529, 0.0529, 0.1166]
  at: [0.1789, 0.8854]
  yaw_deg: -50.7
- id: o8
  name: bottle
  color: light blue
  material: plastic
  shape: cylinder
  size: [0.0585, 0.0585, 0.1841]
  at: [0.237, 0.9179]
  yaw_deg: 66.7
- id: o9
  name: bag
  color: blue
  material: fabric
  shape: rectangle
  size: [0.1085, 0.059, 0.0257]
  at: [-0.14, 0.7046]
  yaw_deg: 61.2
- id: o10
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1512, 0.0549, 0.035]
  at: [-0.2399, 0.5084]
  yaw_deg: -62.2
- id: o11
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0499, 0.0499, 0.097]
  at: [-0.0473, 0.7614]
  yaw_deg: -83.6
- id: o12
  name: jar
  color: transparent
  material: glass
  shape: cylinder
  size: [0.0638, 0.0638, 0.0609]
  at: [0.0647, 0.6311]
  yaw_deg: -21.5
- id: o13
  name: tape
  color: yellow
  material: paper
  shape: circular
  size: [0.0689, 0.0689, 0.0172]
  at: [0.1757, 0.7258]
  yaw_deg: 20.4
- id: o14
  name: tape
  color: blue
  material: paper
  shape: circular
  size: [0.0554, 0.0554, 0.0231]
  at: [0.2705, 0.5396]
  yaw_deg: -53.9
- id: o15
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0582, 0.0582, 0.0965]
  at: [-0.2764, 0.8695]
  yaw_deg: 55.1
- id: o16
  name: tape
  color: brown
  material: plastic
  shape: circular
  size: [0.0665, 0.0665, 0.0283]
  at: [-0.2666, 0.725]
  yaw_deg: -44.1
