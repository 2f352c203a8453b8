# Stacks on the floor.
# Front left (-0.18, 0.63): a tower of four -- a big brown cube a1 (6.5 cm, bottom), yellow a2,
# light blue a3, pink a4 (top).
# Front middle (0.05, 0.62): a tower of two -- dark green cube b1, orange triangular block b2 on top.
# Front right: a gray metal mug m1 on its own.
# Back row, left to right: a red plastic cup u1, a black block k1 on its own, and a purple arch
# block c1 with a small red cube c2 on it.
surface: ground
objects:
  - {id: a1, name: block, color: brown, size: [0.065, 0.065, 0.065], at: [-0.18, 0.63]}
  - {id: a2, name: block, color: yellow, on: a1}
  - {id: a3, name: block, color: light blue, on: a2}
  - {id: a4, name: block, color: pink, on: a3}
  - {id: b1, name: block, color: dark green, at: [0.05, 0.62]}
  - {id: b2, name: block, color: orange, shape: triangular, on: b1}
  - {id: m1, name: mug, color: gray, material: metal, at: [0.24, 0.60]}
  - {id: u1, name: cup, color: red, material: plastic, at: [-0.22, 0.86]}
  - {id: k1, name: block, color: black, at: [-0.02, 0.86]}
  - {id: c1, name: block, color: purple, shape: arch, at: [0.18, 0.84]}
  - {id: c2, name: block, color: red, size: [0.04, 0.04, 0.04], on: c1}
