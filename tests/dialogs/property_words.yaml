name: a property word taught on two objects is a soft modifier, asked about, read back and forgotten
scene: scenes/wobbly.yaml
turns:
  - say: pick up the red can
    expect: {holding: c1}
  - say: objects like this are wobbly
    expect: {holding: c1, reply: "(?i)that is wobbly.*1 wobbly thing.*show me one or two more"}
  - say: put it down
    expect: {holding: null, on_ground: c1}
  - say: the red bowl is wobbly too
    expect: {unchanged: true, reply: "(?i)that is wobbly.*2 wobbly things"}
  - say: is the green block wobbly?
    expect: {unchanged: true, reply: "(?i)^no\\b"}
  - say: is the red block wobbly?
    expect: {unchanged: true, reply: "(?i)^yes\\b"}
  - say: pick up the wobbly block
    expect: {holding: r1, reply: "(?i)wobbly block"}
  - say: put it down
    expect: {holding: null, on_ground: r1}
  - say: what is wobbly?
    expect: {unchanged: true, reply: "(?i)property you taught me on 2 objects.*\\bred\\b.*here, .*red block"}
  - say: the green can is big
    expect: {unchanged: true, reply: "(?i)already know 'big'"}
  - say: forget the word wobbly
    expect: {unchanged: true, reply: "(?i)forgot the word 'wobbly'"}
  - say: pick up the block that is wobbly
    expect: {unchanged: true, holding: null, reply: "(?i)don't know the word 'wobbly'"}
  - say: forget the word wobbly
    expect: {unchanged: true, reply: "(?i)don't know the word 'wobbly'.*nothing to forget"}
