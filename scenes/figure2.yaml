# Paper Fig. 2 / 3: "pick up the cup that is to the right of the leftmost block".
# o1 is the leftmost block, o2 the cup just to its right (the answer), o4 a second cup farther
# right beyond the other block o3, plus a bowl and an apple as distractors.
surface: ground
objects:
  - {id: o1, name: block, color: blue, at: [-0.24, 0.68]}
  - {id: o2, name: cup, color: white, at: [-0.13, 0.70]}
  - {id: o3, name: block, color: yellow, at: [0.02, 0.64]}
  - {id: o4, name: cup, color: red, material: plastic, at: [0.16, 0.68]}
  - {id: o5, name: bowl, color: green, at: [0.05, 0.84]}
  - {id: o6, name: apple, color: red, at: [0.25, 0.86]}
