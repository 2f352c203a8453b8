# Teach "stack": a blue and a yellow block.
surface: ground
objects:
  - {id: b1, name: block, color: blue, at: [-0.12, 0.60]}
  - {id: y1, name: block, color: yellow, at: [0.10, 0.60]}
