surface: ground
objects:
- id: o1
  name: block
  color: light blue
  material: wood
  shape: cuboid
  size: [0.0556, 0.0414, 0.0582]
  at: [-0.2869, 0.6795]
  yaw_deg: -39.3
- id: o2
  name: block
  color: yellow
  material: wood
  shape: cuboid
  size: [0.0518, 0.0318, 0.078]
  'on': o1
  yaw_deg: -39.3
- id: o3
  name: block
  color: red
  material: wood
  shape: cuboid
  size: [0.0301, 0.0317, 0.076]
  at: [0.1138, 0.8162]
  yaw_deg: 3.8
- id: o4
  name: block
  color: pink
  material: wood
  shape: cuboid
  size: [0.0301, 0.0317, 0.0476]
  'on': o3
  yaw_deg: 3.8
- id: o5
  name: box
  color: red
  material: wood
  shape: cuboid
  size: [0.2023, 0.1304, 0.0983]
  at: [0.1407, 0.6133]
  yaw_deg: 47.8
- id: o6
  name: block
  color: black
  material: foam
  shape: cuboid
  size: [0.0452, 0.0509, 0.0753]
  'on': o5
  yaw_deg: 47.8
- id: o7
  name: apple
  color: red
  material: natural
  shape: ellipsoid
  size: [0.0571, 0.0571, 0.0559]
  'on': o5
  yaw_deg: 47.8
- id: o8
  name: jar
  color: white
  material: plastic
  shape: cylinder
  size: [0.058, 0.058, 0.0822]
  at: [-0.2245, 0.8008]
  yaw_deg: -43.6
- id: o9
  name: cup
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0587, 0.0587, 0.0779]
  at: [0.0582, 0.7725]
  yaw_deg: -76.3
- id: o10
  name: pear
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0612, 0.0612, 0.0776]
  at: [-0.178, 0.5166]
  yaw_deg: 73.9
- id: o11
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.1094, 0.0533, 0.1013]
  at: [-0.072, 0.6472]
  yaw_deg: -80.6
- id: o12
  name: cup
  color: white
  material: glass
  shape: cylinder
  size: [0.0626, 0.0626, 0.0903]
  at: [0.2744, 0.8987]
  yaw_deg: -37.8
- id: o13
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1809, 0.0415, 0.0308]
  at: [-0.2715, 0.7568]
  yaw_deg: -30.0
- id: o14
  name: can
  color: green
  material: metal
  shape: cylinder
  size: [0.0565, 0.0565, 0.1156]
  at: [-0.1371, 0.7301]
  yaw_deg: 38.4
- id: o15
  name: pear
  color: brown
  material: plastic
  shape: ellipsoid
  size: [0.0532, 0.0532, 0.0759]
  at: [0.199, 0.7863]
  yaw_deg: 9.2
- id: o16
  name: cup
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0594, 0.0594, 0.0976]
  at: [-0.0312, 0.8106]
  yaw_deg: -39.3
