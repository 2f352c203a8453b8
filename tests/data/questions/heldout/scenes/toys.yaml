# Twelve toy blocks of many shapes, colours and materials on the floor, in three rows.
# Front row (y = 0.56), left to right: red wooden cube k1, blue plastic triangular k2, green arch
# k3, yellow foam cylinder k4, white cube k5.
# Middle row (y = 0.72): orange circular disc k6, purple foam cube k7, dark green flat rectangle
# k8, big light blue cube k9 (6.5 cm).
# Back row (y = 0.87): brown triangular k10, pink cylinder k11, tiny black cube k12 (3 cm).
surface: ground
objects:
  - {id: k1, name: block, color: red, at: [-0.24, 0.56]}
  - {id: k2, name: block, color: blue, shape: triangular, material: plastic, at: [-0.12, 0.56]}
  - {id: k3, name: block, color: green, shape: arch, at: [0.00, 0.56]}
  - {id: k4, name: block, color: yellow, shape: cylinder, material: foam, at: [0.12, 0.56]}
  - {id: k5, name: block, color: white, at: [0.24, 0.56]}
  - {id: k6, name: block, color: orange, shape: circular, at: [-0.18, 0.72]}
  - {id: k7, name: block, color: purple, material: foam, at: [-0.04, 0.72]}
  - {id: k8, name: block, color: dark green, shape: rectangle, at: [0.10, 0.72]}
  - {id: k9, name: block, color: light blue, size: [0.065, 0.065, 0.065], at: [0.24, 0.72]}
  - {id: k10, name: block, color: brown, shape: triangular, at: [-0.12, 0.87]}
  - {id: k11, name: block, color: pink, shape: cylinder, at: [0.10, 0.87]}
  - {id: k12, name: block, color: black, size: [0.03, 0.03, 0.03], at: [0.24, 0.87]}
