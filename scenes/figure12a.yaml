# Paper Fig. 12a: teaching "sort" by color. Two red blocks, two green blocks, a brown box and
# a white box. Teaching script: move the red block on the right (o1) to the brown box (o5);
# move the red block on the left (o2) to the brown box; put the green blocks (o3, o4) in the
# white box (o6).
surface: ground
objects:
  - {id: o1, name: block, color: red, at: [0.14, 0.62]}
  - {id: o2, name: block, color: red, at: [-0.18, 0.60]}
  - {id: o3, name: block, color: green, at: [-0.04, 0.65]}
  - {id: o4, name: block, color: green, at: [0.26, 0.68]}
  - {id: o5, name: box, color: brown, material: paper, at: [-0.15, 0.84]}
  - {id: o6, name: box, color: white, material: paper, at: [0.15, 0.84]}
