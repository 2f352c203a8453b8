surface: ground
objects:
- id: o1
  name: pear
  color: brown
  material: natural
  shape: ellipsoid
  size: [0.0623, 0.0623, 0.0757]
  at: [-0.2833, 0.7442]
  yaw_deg: 3.3
- id: o2
  name: apple
  color: yellow
  material: plastic
  shape: ellipsoid
  size: [0.0554, 0.0554, 0.0565]
  at: [-0.1647, 0.8263]
  yaw_deg: 67.5
- id: o3
  name: apple
  color: green
  material: natural
  shape: ellipsoid
  size: [0.0624, 0.0624, 0.0536]
  at: [-0.0557, 0.5582]
  yaw_deg: -14.5
- id: o4
  name: tape
  color: yellow
  material: plastic
  shape: circular
  size: [0.0615, 0.0615, 0.0236]
  at: [0.1154, 0.8559]
  yaw_deg: -29.8
- id: o5
  name: block
  color: purple
  material: wood
  shape: cuboid
  size: [0.0495, 0.0373, 0.0336]
  at: [-0.2914, 0.5809]
  yaw_deg: -62.5
- id: o6
  name: bottle
  color: green
  material: plastic
  shape: cylinder
  size: [0.0537, 0.0537, 0.15]
  at: [-0.064, 0.7623]
  yaw_deg: -72.2
