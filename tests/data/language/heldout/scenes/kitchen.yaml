# A cluttered table of twelve different things in three loose rows.
# Front (y 0.55), robot's left to right: a1 red apple (-0.24), a2 silver can (-0.08),
# a3 white cup (0.08), a4 orange (0.24).
# Middle (y 0.72): a5 glass bottle, transparent (-0.24), a6 blue mug (-0.08), a7 yellow tape
# roll (0.08), a8 green pear (0.24).
# Back (y 0.88-0.89): a9 brown jar (-0.24, 0.88), a10 white bowl (-0.04, 0.89) with a11, a green
# apple, inside it, a12 red bag (0.20, 0.88).
surface: ground
objects:
  - {id: a1, name: apple, color: red, at: [-0.24, 0.55]}
  - {id: a2, name: can, color: silver, at: [-0.08, 0.55]}
  - {id: a3, name: cup, color: white, at: [0.08, 0.55]}
  - {id: a4, name: orange, color: orange, at: [0.24, 0.55]}
  - {id: a5, name: bottle, color: transparent, material: glass, at: [-0.24, 0.72]}
  - {id: a6, name: mug, color: blue, at: [-0.08, 0.72]}
  - {id: a7, name: tape, color: yellow, at: [0.08, 0.72]}
  - {id: a8, name: pear, color: green, at: [0.24, 0.72]}
  - {id: a9, name: jar, color: brown, at: [-0.24, 0.88]}
  - {id: a10, name: bowl, color: white, at: [-0.04, 0.89]}
  - {id: a11, name: apple, color: green, on: a10}
  - {id: a12, name: bag, color: red, at: [0.20, 0.88]}
