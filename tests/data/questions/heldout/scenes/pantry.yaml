# Containers on a table (0.4 m high).
# Front left: brown paper box x1 holding a red can (x1a) and a white jar (x1b).
# Front right: white box x2 holding a yellow roll of tape (x2a).
# Back right: blue plastic box x3, empty.
# Back left: red bucket q1 holding a green pear (q1a).
# In the middle, a little behind the boxes: a green glass bottle t1 standing on its own.
surface: table
table_height: 0.4
objects:
  - {id: x1, name: box, color: brown, at: [-0.17, 0.62]}
  - {id: x1a, name: can, color: red, on: x1}
  - {id: x1b, name: jar, color: white, material: plastic, on: x1}
  - {id: x2, name: box, color: white, at: [0.17, 0.62]}
  - {id: x2a, name: tape, color: yellow, on: x2}
  - {id: x3, name: box, color: blue, material: plastic, at: [0.17, 0.85]}
  - {id: q1, name: bucket, color: red, at: [-0.17, 0.85]}
  - {id: q1a, name: pear, color: green, on: q1}
  - {id: t1, name: bottle, color: green, material: glass, at: [0.00, 0.79]}
