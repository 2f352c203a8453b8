surface: ground
objects:
- id: o1
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0509, 0.047, 0.0383]
  at: [-0.1819, 0.7035]
  yaw_deg: -73.2
- id: o2
  name: block
  color: purple
  material: foam
  shape: cuboid
  size: [0.0509, 0.0318, 0.053]
  'on': o1
  yaw_deg: -73.2
- id: o3
  name: bowl
  color: black
  material: ceramic
  shape: bowl
  size: [0.1642, 0.1642, 0.0734]
  at: [-0.2416, 0.5585]
  yaw_deg: 56.9
- id: o4
  name: orange
  color: orange
  material: plastic
  shape: ellipsoid
  size: [0.0586, 0.0586, 0.0616]
  'on': o3
  yaw_deg: 56.9
- id: o5
  name: apple
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.0653, 0.0653, 0.0511]
  at: [0.0682, 0.6105]
  yaw_deg: -66.2
- id: o6
  name: mug
  color: black
  material: plastic
  shape: cylinder
  size: [0.0783, 0.0577, 0.0672]
  at: [-0.0207, 0.537]
  yaw_deg: 27.2
- id: o7
  name: block
  color: red
  material: foam
  shape: cuboid
  size: [0.065, 0.0465, 0.074]
  at: [-0.0539, 0.7605]
  yaw_deg: 52.4
- id: o8
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0615, 0.0615, 0.0233]
  at: [0.1822, 0.5561]
  yaw_deg: -80.0
- id: o9
  name: mug
  color: white
  material: plastic
  shape: cylinder
  size: [0.0817, 0.059, 0.0664]
  at: [0.2812, 0.799]
  yaw_deg: 0.4
- id: o10
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.0453, 0.0453, 0.0712]
  at: [-0.1227, 0.6382]
  yaw_deg: -53.2
- id: o11
  name: can
  color: red
  material: metal
  shape: cylinder
  size: [0.0474, 0.0474, 0.1011]
  at: [-0.0216, 0.8875]
  yaw_deg: 46.4
- id: o12
  name: tape
  color: brown
  material: paper
  shape: circular
  size: [0.0559, 0.0559, 0.0161]
  at: [0.0482, 0.7391]
  yaw_deg: -30.7
- id: o13
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0453, 0.0453, 0.0771]
  at: [-0.1337, 0.8855]
  yaw_deg: -53.4
- id: o14
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.1661, 0.0458, 0.0326]
  at: [0.1222, 0.7962]
  yaw_deg: -84.7
- id: o15
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0539, 0.0539, 0.0584]
  at: [-0.0035, 0.6488]
  yaw_deg: -59.6
- id: o16
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0628, 0.0628, 0.0745]
  at: [0.2272, 0.9156]
  yaw_deg: 43.8
- id: o17
  name: mug
  color: red
  material: plastic
  shape: cylinder
  size: [0.0826, 0.0533, 0.0769]
  at: [0.27, 0.505]
  yaw_deg: -28.7
- id: o18
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.0644, 0.0644, 0.0605]
  at: [-0.219, 0.8141]
  yaw_deg: 1.5
- id: o19
  name: bag
  color: brown
  material: paper
  shape: rectangle
  size: [0.0802, 0.0577, 0.025]
  at: [-0.2922, 0.75]
  yaw_deg: 65.5
- id: o20
  name: cup
  color: yellow
  material: glass
  shape: cylinder
  size: [0.0592, 0.0592, 0.0703]
  at: [0.2967, 0.6941]
  yaw_deg: 4.3
