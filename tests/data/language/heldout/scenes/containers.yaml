# Containers empty and full. Two look-alike brown boxes at the back, two bowls at the front.
# n1 brown box (-0.17, 0.82) holding n2 green block and n9 red apple.
# n3 brown box (0.17, 0.82), empty.
# n4 white bowl (-0.19, 0.58), empty.
# n5 blue bowl (0.19, 0.58) holding n6 orange.
# Loose on the floor: n7 red block (0.00, 0.60) between the bowls, n8 green block (0.00, 0.86)
# between the boxes.
surface: ground
objects:
  - {id: n1, name: box, color: brown, at: [-0.17, 0.82]}
  - {id: n2, name: block, color: green, on: n1}
  - {id: n9, name: apple, color: red, on: n1}
  - {id: n3, name: box, color: brown, at: [0.17, 0.82]}
  - {id: n4, name: bowl, color: white, at: [-0.19, 0.58]}
  - {id: n5, name: bowl, color: blue, at: [0.19, 0.58]}
  - {id: n6, name: orange, color: orange, on: n5}
  - {id: n7, name: block, color: red, at: [0.00, 0.60]}
  - {id: n8, name: block, color: green, at: [0.00, 0.86]}
