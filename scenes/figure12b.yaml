# Paper Fig. 12b/c: a new setup to test the learned "sort" task, by color (red vs green) or by
# shape (cuboid vs triangular blocks). Colors and shapes are crossed so the two criteria give
# different answers.
surface: ground
objects:
  - {id: o1, name: block, color: red, shape: cuboid, at: [-0.22, 0.63]}
  - {id: o2, name: block, color: green, shape: triangular, at: [-0.07, 0.60]}
  - {id: o3, name: block, color: red, shape: triangular, at: [0.08, 0.64]}
  - {id: o4, name: block, color: green, shape: cuboid, at: [0.23, 0.61]}
  - {id: o5, name: box, color: brown, material: paper, at: [-0.15, 0.84]}
  - {id: o6, name: box, color: white, material: paper, at: [0.15, 0.84]}
