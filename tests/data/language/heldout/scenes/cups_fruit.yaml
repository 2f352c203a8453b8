# A back row of four cups, a front row of four fruits, a banana lying between the rows.
# Back row (y 0.85), robot's left to right: u1 white cup (-0.24), u2 red cup (-0.08),
# u3 blue cup (0.08), u4 yellow cup (0.24).
# Front row (y 0.60): u5 green apple (-0.24), u6 orange (-0.08), u7 yellow pear (0.08),
# u8 red apple (0.24).
# u9 yellow banana lying along x at (0.00, 0.725), between the rows.
surface: ground
objects:
  - {id: u1, name: cup, color: white, at: [-0.24, 0.85]}
  - {id: u2, name: cup, color: red, material: plastic, at: [-0.08, 0.85]}
  - {id: u3, name: cup, color: blue, at: [0.08, 0.85]}
  - {id: u4, name: cup, color: yellow, at: [0.24, 0.85]}
  - {id: u5, name: apple, color: green, at: [-0.24, 0.60]}
  - {id: u6, name: orange, color: orange, at: [-0.08, 0.60]}
  - {id: u7, name: pear, color: yellow, at: [0.08, 0.60]}
  - {id: u8, name: apple, color: red, at: [0.24, 0.60]}
  - {id: u9, name: banana, color: yellow, at: [0.00, 0.725]}
