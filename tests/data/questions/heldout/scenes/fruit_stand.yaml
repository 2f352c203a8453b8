# Fruit and a paper bag on the floor.
# Front row: a small red apple p1 (left), a yellow pear p2 (middle), an orange p3 (right).
# Middle: a brown paper bag g1 just behind the pear.
# Back row: a green banana p4 lying along x on the left, a green apple p5 on the right.
surface: ground
objects:
  - {id: p1, name: apple, color: red, size: [0.054, 0.054, 0.05], at: [-0.22, 0.56]}
  - {id: p2, name: pear, color: yellow, at: [0.00, 0.57]}
  - {id: p3, name: orange, color: orange, at: [0.22, 0.60]}
  - {id: g1, name: bag, color: brown, material: paper, at: [0.02, 0.74]}
  - {id: p4, name: banana, color: green, at: [-0.20, 0.87]}
  - {id: p5, name: apple, color: green, at: [0.20, 0.88]}
