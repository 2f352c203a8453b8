# Look-alike pairs that differ only in size.
# Front row (y = 0.57), left to right: big white cup c1, small white cup c2, tall blue bottle t1,
# short blue bottle t2.
# Middle row (y = 0.71): big red block k1 (6 cm cube), little red block k2 (3 cm cube), a flat
# yellow plate-like block k3 (rectangle, 1.2 cm high) and a tall thin green block k4 (8 cm high,
# 4 cm wide): k1 is the biggest block, k4 the tallest.
# Back row (y = 0.87): a small brown box x2 on the left and a big brown box x1 on the right.
surface: ground
objects:
  - {id: c1, name: cup, color: white, size: [0.065, 0.065, 0.10], at: [-0.25, 0.57]}
  - {id: c2, name: cup, color: white, size: [0.05, 0.05, 0.06], at: [-0.12, 0.57]}
  - {id: t1, name: bottle, color: blue, size: [0.05, 0.05, 0.19], at: [0.04, 0.57]}
  - {id: t2, name: bottle, color: blue, size: [0.05, 0.05, 0.11], at: [0.17, 0.57]}
  - {id: k1, name: block, color: red, size: [0.06, 0.06, 0.06], at: [-0.24, 0.71]}
  - {id: k2, name: block, color: red, size: [0.03, 0.03, 0.03], at: [-0.12, 0.71]}
  - {id: k3, name: block, color: yellow, shape: rectangle, size: [0.07, 0.05, 0.012], at: [0.01, 0.71]}
  - {id: k4, name: block, color: green, size: [0.04, 0.04, 0.08], at: [0.14, 0.71]}
  - {id: x1, name: box, color: brown, size: [0.20, 0.14, 0.10], at: [0.17, 0.87]}
  - {id: x2, name: box, color: brown, size: [0.12, 0.10, 0.05], at: [-0.12, 0.87]}
