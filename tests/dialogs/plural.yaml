name: plurals act on each object
scene: scenes/two_red.yaml
turns:
  - say: Put the green blocks in the white box.
    expect: {in: [[g1, b1], [g2, b1]], holding: null}
  - say: move the red block on the right to the ground in front of the white box
    expect: {on_ground: r2, in_front_of: [r2, b1]}
  - say: take the leftmost block
    expect: {holding: r1}
  - say: place it to the left of the white box
    expect: {left_of: [r1, b1], on_ground: r1}
