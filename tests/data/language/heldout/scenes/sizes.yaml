# Objects that differ mainly in size.
# Front row (y 0.60), robot's left to right: z1 big red block (6.5 cm cube, x -0.24), z2 little
# red block (3 cm cube, -0.12), z3 tall blue block (5x5x8 cm, 0.00), z4 short blue block
# (5x5x3.5 cm, 0.12), z5 flat green plate-shaped block (8x6.5x1.5 cm, 0.25).
# Back: z6 big brown box (22x18x10 cm, at -0.17, 0.83), z7 small brown box (12x10x5 cm, at
# 0.07, 0.84), z8 tall white cup (10 cm high, at 0.24, 0.86), z9 short white cup (6 cm high,
# at 0.24, 0.73).
surface: ground
objects:
  - {id: z1, name: block, color: red, size: [0.065, 0.065, 0.065], at: [-0.24, 0.60]}
  - {id: z2, name: block, color: red, size: [0.03, 0.03, 0.03], at: [-0.12, 0.60]}
  - {id: z3, name: block, color: blue, size: [0.05, 0.05, 0.08], at: [0.00, 0.60]}
  - {id: z4, name: block, color: blue, size: [0.05, 0.05, 0.035], at: [0.12, 0.60]}
  - {id: z5, name: block, color: green, shape: rectangle, size: [0.08, 0.065, 0.015], at: [0.25, 0.60]}
  - {id: z6, name: box, color: brown, size: [0.22, 0.18, 0.10], at: [-0.17, 0.83]}
  - {id: z7, name: box, color: brown, size: [0.12, 0.10, 0.05], at: [0.07, 0.84]}
  - {id: z8, name: cup, color: white, size: [0.06, 0.06, 0.10], at: [0.24, 0.86]}
  - {id: z9, name: cup, color: white, size: [0.06, 0.06, 0.06], at: [0.24, 0.73]}
