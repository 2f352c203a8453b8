# Two boxes at the back, a bowl at the front, loose things around them.
# x1 brown paper box (-0.17, 0.80) holding x2 red block and x3 yellow block.
# x4 white box (0.17, 0.80), empty.
# x5 green bowl (0.00, 0.58) holding x6 red apple.
# On the floor: x7 red apple (0.00, 0.88) between the boxes at the back, x8 red block
# (-0.20, 0.58) front left, x9 blue block (0.20, 0.60) front right.
surface: ground
objects:
  - {id: x1, name: box, color: brown, at: [-0.17, 0.80]}
  - {id: x2, name: block, color: red, on: x1}
  - {id: x3, name: block, color: yellow, on: x1}
  - {id: x4, name: box, color: white, at: [0.17, 0.80]}
  - {id: x5, name: bowl, color: green, at: [0.00, 0.58]}
  - {id: x6, name: apple, color: red, on: x5}
  - {id: x7, name: apple, color: red, at: [0.00, 0.88]}
  - {id: x8, name: block, color: red, at: [-0.20, 0.58]}
  - {id: x9, name: block, color: blue, at: [0.20, 0.60]}
