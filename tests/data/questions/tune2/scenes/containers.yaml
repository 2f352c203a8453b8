# Containers with things in them, on the floor.
# Front left: a brown box x1 holding a red apple (x1a) and a yellow block (x1b).
# Front middle: a green pear p1 on its own.  Front right: a blue plastic box x2 holding a black
# tape (x2a) and a green can (x2b).
# Back left: an empty yellow bucket q1.  Back middle: a big pink bowl w1 holding an orange (w1a)
# and a green apple (w1b).  Back right: a banana n1 lying along y.
surface: ground
objects:
  - {id: x1, name: box, color: brown, at: [-0.17, 0.62]}
  - {id: x1a, name: apple, color: red, on: x1}
  - {id: x1b, name: block, color: yellow, on: x1}
  - {id: p1, name: pear, color: green, at: [0.00, 0.60]}
  - {id: x2, name: box, color: blue, material: plastic, at: [0.17, 0.62]}
  - {id: x2a, name: tape, color: black, on: x2}
  - {id: x2b, name: can, color: green, on: x2}
  - {id: q1, name: bucket, color: yellow, at: [-0.23, 0.86]}
  - {id: w1, name: bowl, color: pink, size: [0.18, 0.18, 0.07], at: [0.00, 0.85]}
  - {id: w1a, name: orange, color: orange, on: w1}
  - {id: w1b, name: apple, color: green, on: w1}
  - {id: n1, name: banana, color: yellow, yaw_deg: 90, at: [0.22, 0.86]}
