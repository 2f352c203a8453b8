# Eleven blocks in two sizes: big (6.5 cm cubes) and small (3.5 cm cubes), loosely gridded.
# Back (y 0.88), robot's left to right: m1 big red (-0.24), m2 small blue (-0.08),
# m3 big red (0.08), m4 small red (0.24).
# Middle (y 0.71): m5 big blue (-0.24), m6 small red (-0.08), m7 big green (0.08),
# m8 big blue (0.24).
# Front (y 0.54): m9 small green (-0.16), m10 big yellow (0.00), m11 big red (0.16).
# Reds: big m1, m3, m11 and small m4, m6. Blues: big m5, m8, small m2. Greens: big m7, small m9.
surface: ground
objects:
  - {id: m1, name: block, color: red, size: [0.065, 0.065, 0.065], at: [-0.24, 0.88]}
  - {id: m2, name: block, color: blue, size: [0.035, 0.035, 0.035], at: [-0.08, 0.88]}
  - {id: m3, name: block, color: red, size: [0.065, 0.065, 0.065], at: [0.08, 0.88]}
  - {id: m4, name: block, color: red, size: [0.035, 0.035, 0.035], at: [0.24, 0.88]}
  - {id: m5, name: block, color: blue, size: [0.065, 0.065, 0.065], at: [-0.24, 0.71]}
  - {id: m6, name: block, color: red, size: [0.035, 0.035, 0.035], at: [-0.08, 0.71]}
  - {id: m7, name: block, color: green, size: [0.065, 0.065, 0.065], at: [0.08, 0.71]}
  - {id: m8, name: block, color: blue, size: [0.065, 0.065, 0.065], at: [0.24, 0.71]}
  - {id: m9, name: block, color: green, size: [0.035, 0.035, 0.035], at: [-0.16, 0.54]}
  - {id: m10, name: block, color: yellow, size: [0.065, 0.065, 0.065], at: [0.00, 0.54]}
  - {id: m11, name: block, color: red, size: [0.065, 0.065, 0.065], at: [0.16, 0.54]}
