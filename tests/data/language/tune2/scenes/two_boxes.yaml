# Two boxes at the back, each holding two blocks, plus loose copies of those colours on the floor:
# brown box (left) holds red + blue, white box (right) holds green + red; loose red, green and
# blue blocks in a front row and a loose yellow block between the boxes.
surface: ground
objects:
  - {id: tb1, name: box, color: brown, at: [-0.18, 0.81]}
  - {id: tb2, name: block, color: red, on: tb1}
  - {id: tb3, name: block, color: blue, on: tb1}
  - {id: tb4, name: box, color: white, at: [0.16, 0.81]}
  - {id: tb5, name: block, color: green, on: tb4}
  - {id: tb6, name: block, color: red, on: tb4}
  - {id: tb7, name: block, color: red, at: [-0.20, 0.58]}
  - {id: tb8, name: block, color: green, at: [0.00, 0.58]}
  - {id: tb9, name: block, color: blue, at: [0.20, 0.58]}
  - {id: tb10, name: block, color: yellow, at: [-0.01, 0.81]}
