name: history, undo and "no, the other one" put things back where they were
scene: scenes/two_red.yaml
turns:
  - say: put the red block on the left in the white box
    expect: {in: [r1, b1], holding: null}
  - say: no, the other one
    expect: {in: [r2, b1], on_ground: r1, left_of: [r1, g1], holding: null, reply: "(?i)put it back.*ok, i put"}
  - say: what did you do?
    expect: {unchanged: true, reply: "(?i)1\\. i put the red block in the white box"}
  - say: undo
    expect: {on_ground: r2, right_of: [r2, g1], holding: null, reply: "(?i)back where it was"}
  - say: undo
    expect: {unchanged: true, reply: "(?i)nothing to undo"}
  - say: pick up the green block at the back
    expect: {holding: g2}
  - say: undo that
    expect: {holding: null, on_ground: g2, behind: [g2, g1], reply: "(?i)put it back"}
