name: ambiguity asks which, then acts on the answer
scene: scenes/two_red.yaml
turns:
  - say: pick up the red block
    expect: {holding: null, unchanged: true, reply: "(?i)which red block.*(left.*right|right.*left)"}
  - say: the one on the left
    expect: {holding: r1, grounded: r1}
  - say: put it down to the right of the green block in the front
    expect: {on_ground: r1, right_of: [r1, g1], holding: null}
  - say: grab the red block
    expect: {unchanged: true, reply: "(?i)which"}
  - say: the right one
    expect: {holding: r2}
  - say: drop it in the white box
    expect: {in: [r2, b1], holding: null}
