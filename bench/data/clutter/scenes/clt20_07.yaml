surface: ground
objects:
- id: o1
  name: block
  color: red
  material: plastic
  shape: cuboid
  size: [0.0421, 0.0507, 0.0718]
  at: [0.2946, 0.9004]
  yaw_deg: -79.4
- id: o2
  name: block
  color: pink
  material: foam
  shape: cuboid
  size: [0.0421, 0.0476, 0.0658]
  'on': o1
  yaw_deg: -79.4
- id: o3
  name: bowl
  color: white
  material: wood
  shape: bowl
  size: [0.1731, 0.1731, 0.0541]
  at: [0.0743, 0.8281]
  yaw_deg: -16.4
- id: o4
  name: block
  color: dark green
  material: plastic
  shape: cuboid
  size: [0.0429, 0.0525, 0.0539]
  'on': o3
  yaw_deg: -16.4
- id: o5
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0526, 0.0526, 0.0502]
  'on': o3
  yaw_deg: -16.4
- id: o6
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1696, 0.06, 0.0281]
  at: [0.2455, 0.8293]
  yaw_deg: -57.3
- id: o7
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0627, 0.0627, 0.0607]
  at: [-0.2832, 0.5737]
  yaw_deg: -1.8
- id: o8
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1662, 0.044, 0.0337]
  at: [-0.0331, 0.6179]
  yaw_deg: -19.7
- id: o9
  name: banana
  color: green
  material: plastic
  shape: ellipsoid
  size: [0.1564, 0.0441, 0.0287]
  at: [-0.1334, 0.8824]
  yaw_deg: 46.2
- id: o10
  name: bag
  color: black
  material: fabric
  shape: bag
  size: [0.1062, 0.0505, 0.0926]
  at: [0.2945, 0.6237]
  yaw_deg: 82.4
- id: o11
  name: orange
  color: orange
  material: natural
  shape: ellipsoid
  size: [0.0624, 0.0624, 0.0547]
  at: [-0.2274, 0.8816]
  yaw_deg: 32.4
- id: o12
  name: can
  color: silver
  material: metal
  shape: cylinder
  size: [0.047, 0.047, 0.0633]
  at: [-0.228, 0.5331]
  yaw_deg: -34.3
- id: o13
  name: banana
  color: yellow
  material: natural
  shape: ellipsoid
  size: [0.152, 0.0527, 0.0287]
  at: [0.1445, 0.6295]
  yaw_deg: -26.6
- id: o14
  name: bag
  color: blue
  material: plastic
  shape: bag
  size: [0.1115, 0.0595, 0.1081]
  at: [-0.0264, 0.5063]
  yaw_deg: -18.4
- id: o15
  name: bottle
  color: green
  material: glass
  shape: cylinder
  size: [0.0489, 0.0489, 0.1441]
  at: [-0.2925, 0.8652]
  yaw_deg: -76.1
- id: o16
  name: banana
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.1605, 0.0495, 0.0357]
  at: [-0.2651, 0.6543]
  yaw_deg: 22.5
- id: o17
  name: mug
  color: red
  material: ceramic
  shape: cylinder
  size: [0.0723, 0.0574, 0.0768]
  at: [-0.0663, 0.8083]
  yaw_deg: -87.9
- id: o18
  name: jar
  color: brown
  material: glass
  shape: cylinder
  size: [0.0552, 0.0552, 0.0607]
  at: [-0.0039, 0.6874]
  yaw_deg: 84.5
- id: o19
  name: apple
  color: red
  material: plastic
  shape: ellipsoid
  size: [0.061, 0.061, 0.0599]
  at: [-0.1651, 0.5912]
  yaw_deg: -34.5
- id: o20
  name: pear
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0582, 0.0582, 0.0874]
  at: [0.1102, 0.5637]
  yaw_deg: 82.9
