name: compound commands run step by step; one hand asks which first
scene: scenes/two_red.yaml
turns:
  - say: pick up the red block on the left and the red block on the right
    expect: {unchanged: true, holding: null, reply: "(?i)only one hand.*which first"}
  - say: the one on the right
    expect: {holding: r2}
  - say: put it down
    expect: {holding: null, on_ground: r2}
  - say: pick up the green block in the front and put it on the red block on the left
    expect: {on: [g1, r1], holding: null, reply: "(?i)picked up.*put"}
  - say: undo
    expect: {on_ground: g1, holding: null}
