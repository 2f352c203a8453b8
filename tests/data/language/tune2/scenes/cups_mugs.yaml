# Look-alike cups and mugs at different distances: three white cups in a column on the left,
# two white mugs in the middle, a red cup and a red mug on the right, a blue cup at the back
# right and a yellow block at the front right.
surface: ground
objects:
  - {id: cm1, name: cup, color: white, at: [-0.22, 0.56]}
  - {id: cm2, name: cup, color: white, at: [-0.22, 0.72]}
  - {id: cm3, name: cup, color: white, at: [-0.22, 0.88]}
  - {id: cm4, name: mug, color: white, at: [-0.04, 0.62]}
  - {id: cm5, name: mug, color: white, at: [-0.04, 0.84]}
  - {id: cm6, name: cup, color: red, at: [0.12, 0.56]}
  - {id: cm7, name: mug, color: red, at: [0.12, 0.73]}
  - {id: cm8, name: cup, color: blue, at: [0.26, 0.87]}
  - {id: cm9, name: block, color: yellow, at: [0.26, 0.63]}
