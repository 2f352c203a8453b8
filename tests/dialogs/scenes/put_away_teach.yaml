# Teach "put away": a red and a yellow block, one brown box.
surface: ground
objects:
  - {id: r1, name: block, color: red, at: [-0.20, 0.58]}
  - {id: y1, name: block, color: yellow, at: [0.02, 0.60]}
  - {id: bx, name: box, color: brown, at: [0.12, 0.82]}
