# Pairs that differ in size, plus a flat tray-like box.
# e1 big blue bowl (18 cm across, at -0.19, 0.80) holding e8, a small (3.5 cm) red block.
# e2 small blue bowl (12 cm across, at 0.05, 0.84), empty.
# e3 tall green bottle (19 cm, at 0.24, 0.84) and e4 short green bottle (11 cm, at 0.24, 0.66).
# e5 big yellow block (6.5 cm cube, at -0.24, 0.57) and e6 tiny yellow block (3 cm cube,
# at -0.12, 0.57).
# e7 flat red box (a 3 cm deep tray, 16x12 cm, at 0.05, 0.60), empty.
surface: ground
objects:
  - {id: e1, name: bowl, color: blue, size: [0.18, 0.18, 0.08], at: [-0.19, 0.80]}
  - {id: e8, name: block, color: red, size: [0.035, 0.035, 0.035], on: e1}
  - {id: e2, name: bowl, color: blue, size: [0.12, 0.12, 0.045], at: [0.05, 0.84]}
  - {id: e3, name: bottle, color: green, size: [0.06, 0.06, 0.19], at: [0.24, 0.84]}
  - {id: e4, name: bottle, color: green, size: [0.045, 0.045, 0.11], at: [0.24, 0.66]}
  - {id: e5, name: block, color: yellow, size: [0.065, 0.065, 0.065], at: [-0.24, 0.57]}
  - {id: e6, name: block, color: yellow, size: [0.03, 0.03, 0.03], at: [-0.12, 0.57]}
  - {id: e7, name: box, color: red, shape: rectangle, size: [0.16, 0.12, 0.03], at: [0.05, 0.60]}
