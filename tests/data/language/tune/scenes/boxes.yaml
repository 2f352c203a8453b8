# Containers with contents.
# Front left: brown paper box x1 holding a red block (x1a) and a blue block (x1b).
# Front right: white box x2 holding one red block (x2a).
# Back right: blue box x3, empty.
# Back left: green bowl w1 holding an orange (w1a).
# On the floor: a red block r1 in front, between the brown and the white box, and a green block
# g1 at the back, between the bowl and the blue box. Nothing lies between r1 and g1.
surface: ground
objects:
  - {id: x1, name: box, color: brown, at: [-0.17, 0.60]}
  - {id: x1a, name: block, color: red, on: x1}
  - {id: x1b, name: block, color: blue, on: x1}
  - {id: x2, name: box, color: white, at: [0.17, 0.60]}
  - {id: x2a, name: block, color: red, on: x2}
  - {id: x3, name: box, color: blue, material: plastic, at: [0.17, 0.84]}
  - {id: w1, name: bowl, color: green, at: [-0.17, 0.84]}
  - {id: w1a, name: orange, color: orange, on: w1}
  - {id: r1, name: block, color: red, at: [0.00, 0.62]}
  - {id: g1, name: block, color: green, at: [0.00, 0.86]}
