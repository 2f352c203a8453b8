# Twelve mixed objects in three loose rows.
# Front (y ~ 0.56), left to right: red apple o1, blue mug o2, silver can o3, red cup o4.
# Middle (y ~ 0.72): yellow banana o5 (lying along x), green pear o6, white tape o7, green bottle o8.
# Back (y ~ 0.88): brown bag o9, transparent jar o10, orange o11, purple block o12.
surface: ground
objects:
  - {id: o1, name: apple, color: red, at: [-0.26, 0.56]}
  - {id: o2, name: mug, color: blue, at: [-0.12, 0.56]}
  - {id: o3, name: can, color: silver, at: [0.03, 0.56]}
  - {id: o4, name: cup, color: red, material: plastic, at: [0.16, 0.56]}
  - {id: o5, name: banana, color: yellow, at: [-0.20, 0.72]}
  - {id: o6, name: pear, color: green, at: [0.00, 0.72]}
  - {id: o7, name: tape, color: white, at: [0.13, 0.72]}
  - {id: o8, name: bottle, color: green, at: [0.26, 0.72]}
  - {id: o9, name: bag, color: brown, at: [-0.22, 0.88]}
  - {id: o10, name: jar, color: transparent, at: [-0.06, 0.88]}
  - {id: o11, name: orange, color: orange, at: [0.09, 0.88]}
  - {id: o12, name: block, color: purple, at: [0.24, 0.88]}
