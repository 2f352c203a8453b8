name: refusals leave the world unchanged
scene: scenes/two_red.yaml
turns:
  - say: put it down on the green block
    expect: {unchanged: true, holding: null, reply: "(?i)not holding|hand is empty"}
  - say: pick up the purple block
    expect: {unchanged: true, holding: null, reply: "(?i)no purple"}
  - say: pick up the glorpy block
    expect: {unchanged: true, holding: null, reply: "(?i)glorpy"}
  - say: pick up the cup
    expect: {unchanged: true, holding: null, reply: "(?i)no cup|don't see"}
  - say: pick up the green block that is in front of the white box
    expect: {holding: g1, grounded: g1}
  - say: pick up the red block on the left
    expect: {holding: g1, unchanged: true, reply: "(?i)already holding"}
  - say: put it on the leftmost red block
    expect: {on: [g1, r1], holding: null}
