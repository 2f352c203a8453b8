# Look-alike pairs.
# p1 red cup (-0.24, 0.58) and p2 red cup (-0.24, 0.84): one behind the other on the left.
# p3 white mug (-0.05, 0.60) and p4 white mug (0.10, 0.60): side by side at the front.
# p5 silver can (0.03, 0.84) and p6 silver can (0.24, 0.84): side by side at the back.
# p7 yellow banana (0.25, 0.62) lying along y; p8 orange (-0.11, 0.86).
surface: ground
objects:
  - {id: p1, name: cup, color: red, material: plastic, at: [-0.24, 0.58]}
  - {id: p2, name: cup, color: red, material: plastic, at: [-0.24, 0.84]}
  - {id: p3, name: mug, color: white, at: [-0.05, 0.60]}
  - {id: p4, name: mug, color: white, at: [0.10, 0.60]}
  - {id: p5, name: can, color: silver, at: [0.03, 0.84]}
  - {id: p6, name: can, color: silver, at: [0.24, 0.84]}
  - {id: p7, name: banana, color: yellow, yaw_deg: 90, at: [0.25, 0.62]}
  - {id: p8, name: orange, color: orange, at: [-0.11, 0.86]}
